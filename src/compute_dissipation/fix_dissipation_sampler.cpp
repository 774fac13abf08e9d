#include "compute_dissipation/fix_dissipation_sampler.h"

#include "compute_dissipation/compute_dissipation.h"
#include <cmath>
#include <cstdint>
#include <cstring>

#include "atom.h"
#include "comm.h"
#include "domain.h"
#include "error.h"
#include "modify.h"
#include "update.h"

using namespace LAMMPS_NS;

FixDissipationSampler::FixDissipationSampler(LAMMPS* lmp, int narg, char** arg) : Fix(lmp, narg, arg) {
  if (narg != 4) error->all(FLERR, "fix dissipation/sampler is internal to compute dissipation");
  compute_id_ = arg[3];
  comm_forward = 6;  // v, omega
  restart_global = 1;
}

int FixDissipationSampler::setmask() { return FixConst::PRE_FORCE | FixConst::POST_FORCE | FixConst::END_OF_STEP; }

void FixDissipationSampler::pre_force(int) {
  if (compute_->tracks_events()) compute_->events_before_force();
}

void FixDissipationSampler::post_run() {
  if (!compute_) return;
  compute_->end_of_run();
  compute_->compute_vector();  // current between runs (print, variables), with the run's last time share
}

void FixDissipationSampler::init() {
  const int k = modify->find_compute(compute_id_.c_str());
  compute_ = k >= 0 ? dynamic_cast<ComputeDissipation*>(modify->compute[k]) : nullptr;
  if (!compute_) error->all(FLERR, "fix dissipation/sampler: its compute dissipation no longer exists");
  if (!pending_restart_.empty()) {
    compute_->restore_statistics(pending_restart_.data(), static_cast<int>(pending_restart_.size()));
    pending_restart_.clear();
  }
}

void FixDissipationSampler::setup(int) {
  // the advice needs the wall fix's pressure: if that fix sets up after this
  // one (the compute was defined first), check at the end of the first step
  timestep_check_pending_ = !compute_->check_timestep();
  if (compute_->ledger_on()) compute_->ledger_setup();
  compute_->compute_vector();  // current after `run 0` too (init resets it), restored statistics included
  if (compute_->array_flag) compute_->compute_array();
}

// The record in a restart file: {kRecordMagic, n, the n values of the
// statistics, their checksum}. Files written before the magic hold {n, the
// values}. The engine does not tell a fix its record's size, so the count is
// checked against the largest record a compute can write before anything is
// read past it, and the checksum (or, for old files, the statistics' own
// header) against the values.
namespace {
constexpr double kRecordMagic = -2.0260122e21;  // never a count
constexpr double kMaxRecordValues = 4e6;        // far above any compute's statistics (profile 10000 bins: ~2e5)
double checksum(const double* v, int n) {
  std::uint64_t h = 1469598103934665603ull;  // FNV-1a over the bytes, as a double below 2^53
  const auto* b = reinterpret_cast<const unsigned char*>(v);
  for (std::size_t k = 0; k < n * sizeof(double); ++k) h = (h ^ b[k]) * 1099511628211ull;
  return static_cast<double>(h >> 11);
}
}  // namespace

void FixDissipationSampler::write_restart(FILE* fp) {
  const std::vector<double> data = compute_ ? compute_->statistics() : std::vector<double>();
  if (comm->me == 0) {
    const int n = static_cast<int>(data.size());
    const int size = static_cast<int>((n + 3) * sizeof(double));
    const double head[2] = {kRecordMagic, static_cast<double>(n)};
    const double sum = checksum(data.data(), n);
    std::fwrite(&size, sizeof(int), 1, fp);
    std::fwrite(head, sizeof(double), 2, fp);
    std::fwrite(data.data(), sizeof(double), data.size(), fp);
    std::fwrite(&sum, sizeof(double), 1, fp);
  }
}

void FixDissipationSampler::restart(char* buf) {
  double first;
  std::memcpy(&first, buf, sizeof(double));
  const bool tagged = first == kRecordMagic;
  double count = first;
  if (tagged) std::memcpy(&count, buf + sizeof(double), sizeof(double));
  if (!(count >= 0.0 && count <= kMaxRecordValues && count == std::floor(count)))
    error->all(FLERR, "fix dissipation/sampler: the restart file's record of compute dissipation is corrupt "
                      "(its value count); give the compute another ID to start new statistics");
  const int n = static_cast<int>(count);
  const char* values = buf + (tagged ? 2 : 1) * sizeof(double);
  pending_restart_.resize(n);
  std::memcpy(pending_restart_.data(), values, n * sizeof(double));
  if (tagged) {
    double sum;
    std::memcpy(&sum, values + n * sizeof(double), sizeof(double));
    if (sum != checksum(pending_restart_.data(), n))
      error->all(FLERR, "fix dissipation/sampler: the restart file's record of compute dissipation is corrupt "
                        "(checksum); give the compute another ID to start new statistics");
  }
}

void FixDissipationSampler::post_force(int) {
  if (compute_->ledger_on()) compute_->ledger_after_force();
  if (compute_->tracks_events()) compute_->events_after_force();
  if (compute_->is_sample_step(update->ntimestep)) compute_->sample_forces();
}

void FixDissipationSampler::end_of_step() {
  // the running means are current at every step (refreshed at each sample,
  // setup and the end of a run): lets scripts read c_ID[n] between runs
  // whether or not the last step was sampled
  // (with keyword ledger the vector changes at every step: thermo and
  // variables call compute_vector(), which sums the ledger over the ranks)
  if (compute_->ledger_on())
    compute_->ledger_end_of_step();
  else
    compute_->invoked_vector = update->ntimestep;
  if (compute_->array_flag) compute_->invoked_array = update->ntimestep;  // filled at each sample
  if (timestep_check_pending_) {
    compute_->check_timestep();
    timestep_check_pending_ = false;
  }
  if (compute_->tracks_events()) compute_->wall_events_after_step();
  if (!compute_->is_sample_step(update->ntimestep)) return;
  comm->forward_comm_fix(this);
  compute_->finish_sample();
  compute_->compute_vector();  // the statistics change only here: the vector is theirs until the next sample
}

void FixDissipationSampler::pack_velocities(int n, const int* list, double* buf, int pbc_flag, const int* pbc) const {
  // An image across a periodic boundary that `fix deform ... remap v` deforms
  // moves with the boundary: its velocity is the atom's plus the box's rate of
  // change across that boundary (pbc[k] = -1, 0, 1 images per direction;
  // h_rate = d/dt of the box lengths x y z and tilts yz xz xy), the velocity
  // the engines' own ghost communication gives the pair style.
  double dv[3] = {0.0, 0.0, 0.0};
  const bool shift = pbc_flag && domain->deform_vremap;
  if (shift) {
    const double* h = domain->h_rate;
    dv[0] = pbc[0] * h[0] + pbc[5] * h[5] + pbc[4] * h[4];
    dv[1] = pbc[1] * h[1] + pbc[3] * h[3];
    dv[2] = pbc[2] * h[2];
  }
  int m = 0;
  for (int k = 0; k < n; ++k) {
    const int i = list[k];
    const bool moves = shift && (atom->mask[i] & domain->deform_groupbit);
    for (int d = 0; d < 3; ++d) buf[m++] = atom->v[i][d] + (moves ? dv[d] : 0.0);
    for (int d = 0; d < 3; ++d) buf[m++] = atom->omega[i][d];
  }
}

void FixDissipationSampler::unpack_velocities(int n, int first, const double* buf) {
  int m = 0;
  for (int i = first; i < first + n; ++i) {
    for (int d = 0; d < 3; ++d) atom->v[i][d] = buf[m++];
    for (int d = 0; d < 3; ++d) atom->omega[i][d] = buf[m++];
  }
}
