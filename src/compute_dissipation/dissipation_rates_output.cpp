// compute dissipation/atom and dissipation/local: the rates of each grain and
// of each contact at a sample step, from the sample's own contacts (the same
// force-pass forces and full-step velocities its global sums use), by the
// columns of src/core/contact_rate_columns.def [energy/time].
//
// Booking (src/core/contact_rates_split.h): a grain-grain contact half on
// each grain, a fix wall/gran contact on its grain, each share on the rank
// that owns the grain:
//  - newton on (LAMMPS): a pair with a ghost is listed on one rank, which
//    books both halves; the ghosts' shares go to their owners by the engine's
//    reverse communication (comm_reverse columns), as LAMMPS' per-atom
//    computes do;
//  - newton off (LIGGGHTS always, LAMMPS by choice): such a pair is listed on
//    both ranks and the global sums keep it where tag i < tag j
//    (contact_loop.h); each rank books the half of its own grain, from the
//    kept copy or from its mirror (the other copy, re-evaluated the same way
//    and used for nothing else). The engines size no reverse-communication
//    buffers with newton off.
// dissipation/local keeps one row per contact on the rank that counts it:
// tag i, tag j (0 for a wall contact), the columns.
//
// The values belong to the sample step that made them: at any other step
// (and at a run's set-up, which may sort or move atoms) compute_peratom() and
// compute_local() stop with an ERROR naming the compute and the step, never
// returning the last sample's numbers as if they were current.
#include <algorithm>
#include <string>

#include "atom.h"
#include "comm.h"
#include "force.h"
#include "memory.h"
#include "update.h"

#include "compute_dissipation/compute_dissipation.h"

using namespace LAMMPS_NS;
using friction::DissipationOutput;
namespace rate = friction::rate;

void ComputeDissipation::construct_rates_output() {
  array_atom = nullptr;  // (LIGGGHTS' Compute leaves them unset)
  vector_atom = nullptr;
  array_local = nullptr;
  vector_local = nullptr;
  if (output_ == DissipationOutput::kAtom) {
    peratom_flag = 1;
    size_peratom_cols = rate::kNumColumns;
    comm_reverse = rate::kNumColumns;
  } else if (output_ == DissipationOutput::kLocal) {
    local_flag = 1;
    size_local_rows = 0;
    size_local_cols = rate::kLocalColumns;
  }
}

void ComputeDissipation::destroy_rates_output() {
  if (array_atom) memory->destroy(array_atom);
  if (array_local) memory->destroy(array_local);
  array_atom = array_local = nullptr;
}

void ComputeDissipation::begin_rates() {
  rates_step_ = -1;
  if (output_ == DissipationOutput::kLocal) {
    rows_.clear();
    return;
  }
  if (atom->nmax > nmax_rates_) {  // rows for every local and ghost atom
    if (array_atom) memory->destroy(array_atom);
    nmax_rates_ = atom->nmax;
    memory->create(array_atom, nmax_rates_, rate::kNumColumns, "dissipation/atom:array_atom");
  }
  const int n = atom->nlocal + atom->nghost;
  for (int i = 0; i < n; ++i) std::fill(array_atom[i], array_atom[i] + rate::kNumColumns, 0.0);
}

void ComputeDissipation::wall_contact(int grain, const friction::ContactRates& r) {
  double cols[rate::kNumColumns];
  friction::rate_columns(r, cols);
  if (output_ == DissipationOutput::kAtom) {
    friction::book_contact(cols, friction::kWallShare, array_atom[grain]);
    return;
  }
  rows_.push_back(static_cast<double>(atom->tag[grain]));
  rows_.push_back(0.0);  // a wall
  rows_.insert(rows_.end(), cols, cols + rate::kNumColumns);
}

void ComputeDissipation::finish_rates() {
  // the pair style's contacts of the sample, with the full-step velocities the
  // sampler has just sent to the ghosts (as gather_second_stage)
  double **v = atom->v, **omega = atom->omega;
  double cols[rate::kNumColumns];
  const auto columns_of = [&](const StoredContact& sc) {
    friction::rate_columns(friction::contact_rates(sc.forces, v[sc.i], v[sc.j], omega[sc.i], omega[sc.j]), cols);
  };
  const bool ghosts_here = force->newton_pair != 0;  // else the ghost's owner books its half (mirrored_)
  const int nlocal = atom->nlocal;
  for (const StoredContact& sc : stored_) {
    columns_of(sc);
    if (output_ == DissipationOutput::kAtom) {
      friction::book_contact(cols, friction::kPairShare, array_atom[sc.i]);
      if (ghosts_here || sc.j < nlocal) friction::book_contact(cols, friction::kPairShare, array_atom[sc.j]);
    } else {
      rows_.push_back(static_cast<double>(atom->tag[sc.i]));
      rows_.push_back(static_cast<double>(atom->tag[sc.j]));
      rows_.insert(rows_.end(), cols, cols + rate::kNumColumns);
    }
  }
  for (const StoredContact& sc : mirrored_) {  // (empty but with newton off)
    columns_of(sc);
    friction::book_contact(cols, friction::kPairShare, array_atom[sc.i]);
  }
  if (output_ == DissipationOutput::kAtom) {
    if (ghosts_here) comm->reverse_comm_compute(this);  // the ghosts' shares to their owners
  } else {
    const int nrows = static_cast<int>(rows_.size() / rate::kLocalColumns);
    if (nrows > maxrows_ || !array_local) {
      if (array_local) memory->destroy(array_local);
      maxrows_ = std::max(nrows, 1);
      memory->create(array_local, maxrows_, rate::kLocalColumns, "dissipation/local:array_local");
    }
    for (int k = 0; k < nrows; ++k)
      std::copy(rows_.begin() + k * rate::kLocalColumns, rows_.begin() + (k + 1) * rate::kLocalColumns,
                array_local[k]);
    size_local_rows = nrows;
  }
  rates_step_ = update->ntimestep;
}

int ComputeDissipation::pack_reverse_comm(int n, int first, double* buf) {
  int m = 0;
  for (int i = first; i < first + n; ++i)
    for (int k = 0; k < rate::kNumColumns; ++k) buf[m++] = array_atom[i][k];
  return m;
}

void ComputeDissipation::unpack_reverse_comm(int n, int* list, double* buf) {
  int m = 0;
  for (int i = 0; i < n; ++i)
    for (int k = 0; k < rate::kNumColumns; ++k) array_atom[list[i]][k] += buf[m++];
}

void ComputeDissipation::require_current_rates(const char* what) const {
  const bigint step = update->ntimestep;
  if (rates_step_ == step) return;
  fail(std::string(id) + ": its " + what + " values were asked for at step " + std::to_string(step) +
       ", which is not one of its sample steps (start " + std::to_string(args_.start) + ", every " +
       std::to_string(args_.every) + (update->setupflag ? "; the set-up of a run is never sampled" : "") +
       "): they are the rates of a sample step only. Output them on sample steps: a dump interval that is a "
       "multiple of `every`, and no dump at a run's first step (a dump writes there when the step is a multiple "
       "of its interval; define it after that step, e.g. after a `run 1`)");
}

void ComputeDissipation::compute_peratom() {
  invoked_peratom = update->ntimestep;
  require_current_rates("per-atom");
}

void ComputeDissipation::compute_local() {
  invoked_local = update->ntimestep;
  require_current_rates("local");
}
