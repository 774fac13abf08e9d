// compute dissipation: one sample. Data movement only: the contact pass in
// the force pass's state (post_force), then at the end of the step the grain
// passes, the reductions over ranks and the core's sample functions
// (src/core/dissipation_sample.h), whose formulas this file does not repeat.
#include <mpi.h>

#include <cmath>
#include <cstring>
#include <string>

#include "atom.h"
#include "domain.h"
#include "fix.h"
#include "force.h"
#include "update.h"

#include "compute_dissipation/compute_dissipation.h"
#include "core/arg_error.h"
#include "core/dissipation_profile.h"
#include "core/sample_sums.h"

using namespace LAMMPS_NS;

namespace {

// The per-atom arrays a sample reads (one place that knows the engines' names).
struct AtomView {
  double **x, **v, **omega, *radius, *rmass;
  int* mask;
  int nlocal;
  explicit AtomView(const Atom* a)
      : x(a->x), v(a->v), omega(a->omega), radius(a->radius), rmass(a->rmass), mask(a->mask), nlocal(a->nlocal) {}
};

}  // namespace

bool ComputeDissipation::is_sample_step(bigint step) const {
  return step >= args_.start && (step - args_.start) % args_.every == 0;
}

void ComputeDissipation::events_after_force() {
  const double lost = seam_->after_force(groupbit);
  // the steps a sample's interval covers: (its step - every, its step]
  if (update->ntimestep > args_.start - args_.every) {
    event_loss_ += lost;
    ++event_steps_;
  }
}

void ComputeDissipation::wall_events_after_step() {
  const DissipationSeam::WallEvents e = seam_->walls_after_step(groupbit);
  if (update->ntimestep > args_.start - args_.every) {
    wall_event_loss_ += e.lost;
    wall_entries_ += e.entries;
    wall_entry_energy_ += e.entry_energy;
    ++wall_event_steps_;
  }
}

void ComputeDissipation::sample_forces() {
  const double t0 = MPI_Wtime();
  if (first_sample_wall_ < 0) first_sample_wall_ = t0;
  check_wall_current();
  stored_.clear();
  mirrored_.clear();
  // ---- contacts: each once, from the engine's loop
  const bool mirrors = output_ == friction::DissipationOutput::kAtom && !force->newton_pair;
  ContactRecorder t(stored_, groupbit, wall_top_bit_, wall_bottom_bit_, mirrors ? &mirrored_ : nullptr);
  seam_->contact_pass(t);
  if (args_.ledger) ledger_sample_check();
  force_pass_ = friction::SampleInput();
  force_pass_.n_contacts = t.n_contacts;
  force_pass_.n_sliding = t.n_sliding;
  force_pass_.elastic = law_.elastic_factor * t.elastic + t.cohesive + t.hysteresis;  // the contacts' stored energy
  force_pass_.cohesive = t.cohesive;
  force_pass_.n_roll_limit = t.n_roll_limit;
  force_pass_.roll_elastic = t.roll_elastic;
  // events since the last sample (jkr pull-offs) as a rate over the steps they were gathered in
  force_pass_.pulloff = event_steps_ > 0 ? event_loss_ / (static_cast<double>(event_steps_) * update->dt) : 0.0;
  event_loss_ = 0.0;
  event_steps_ = 0;
  force_pass_.top_contacts = {t.wall_n[0], t.wall_y[0], t.wall_vx[0]};
  force_pass_.bottom_contacts = {t.wall_n[1], t.wall_y[1], t.wall_vx[1]};
  if (seam_->has_gran_walls()) seam_->save_half_step();  // the engine's wall contacts are taken at the end of the step
  if (args_.check_forces && !run_checked_) {  // the first sample of the run
    save_engine_forces();
    check_pending_ = run_checked_ = true;
  }
  sample_time_ += MPI_Wtime() - t0;
  pending_ = true;
}

void ComputeDissipation::gather_grains(friction::SampleInput& in) const {
  const AtomView a(atom);
  for (int i = 0; i < a.nlocal; ++i) {
    const int m = a.mask[i];
    // wall grains (all of them, touching or not): count, sums of y and vx
    if (m & (wall_top_bit_ | wall_bottom_bit_)) friction::add_wall_grain(in, (m & wall_top_bit_) ? 0 : 1, a.x[i][1], a.v[i][0]);
    if (m & groupbit) friction::add_group_grain(in, a.rmass[i], a.radius[i], a.v[i], a.omega[i]);
  }
}

void ComputeDissipation::gather_second_stage(friction::SecondStageSums& sums) const {
  const AtomView a(atom);
  // contacts: rates with the full-step velocities (the sampler fix has just
  // sent v(t+dt), omega(t+dt) to the ghosts)
  for (const StoredContact& sc : stored_) {
    const friction::ContactRates r =
        friction::contact_rates(sc.forces, a.v[sc.i], a.v[sc.j], a.omega[sc.i], a.omega[sc.j]);
    sums.add_contact(r, a.x[sc.i][1], sc.delta, sc.f);
  }
  for (int i = 0; i < a.nlocal; ++i)
    if (a.mask[i] & groupbit) sums.add_grain(a.x[i][1], a.rmass[i], a.radius[i], a.v[i]);
}

void ComputeDissipation::finish_sample() {
  if (!pending_) return;
  pending_ = false;
  const double t0 = MPI_Wtime();
  if (args_.ledger) MPI_Allreduce(ledger_fp_local_, ledger_.fp, 4, MPI_DOUBLE, MPI_SUM, world);
  // ---- stage 1: the force pass's sums and the grains, reduced
  friction::SampleInput local = force_pass_;
  gather_grains(local);
  if (books_rates()) begin_rates();
  local.gran_walls.sink = books_rates() ? this : nullptr;  // dissipation/atom, /local: each wall contact
  if (seam_->has_gran_walls()) seam_->gather_gran_walls(groupbit, local.gran_walls);
  if (books_rates()) finish_rates();
  // the walls' events since the last sample, as rates over the steps they were gathered in
  const double event_time = static_cast<double>(wall_event_steps_) * update->dt;
  sample_event_time_ = event_time;
  local.gran_walls.gamma_jkr = wall_event_steps_ > 0 ? wall_event_loss_ / event_time : 0.0;
  local.gran_walls.entry = wall_event_steps_ > 0 ? wall_entry_energy_ / event_time : 0.0;
  local.gran_walls.n_entries = wall_entries_;
  wall_event_loss_ = wall_entries_ = wall_entry_energy_ = 0.0;
  wall_event_steps_ = 0;
  std::vector<double>& l1 = stage1_local_;
  std::vector<double>& g1 = stage1_global_;
  l1.resize(friction::stage1_size());
  g1.resize(l1.size());
  friction::stage1_to_array(local, l1.data());
  MPI_Allreduce(l1.data(), g1.data(), static_cast<int>(l1.size()), MPI_DOUBLE, MPI_SUM, world);
  check_finite(g1, "the grains and the force pass");
  const friction::SampleInput in = friction::stage1_from_array(g1.data());
  if (!(in.grains.n > 0.0)) {  // the group is empty (no insertion yet): nothing to measure
    run_checked_ = check_pending_ = false;  // check_forces: at the first sample with grains
    run_samples_ += 1;
    run_empty_samples_ += 1;
    sample_time_ += MPI_Wtime() - t0;
    return;
  }
  if (!group_checked_) check_group();  // the first sample with grains: the checks init() could not make
  friction::SampleGeometry geo;
  try {
    geo = friction::sample_geometry(in, layer_, {domain->boxlo[1], domain->boxhi[1]},
                                    domain->xprd * domain->zprd, stats_.memory);
  } catch (const friction::ArgError& e) {
    fail(e.what());
  }
  // ---- stage 2: rates, stresses, kinetic and profile bins, reduced
  friction::SecondStageSums sums(geo, layer_.kind != friction::LayerKind::kBox, args_.profile_bins);
  gather_second_stage(sums);
  std::vector<double>& l2 = stage2_local_;
  std::vector<double>& g2 = stage2_global_;
  l2.resize(sums.size());
  g2.resize(l2.size());
  sums.to_array(l2.data());
  MPI_Allreduce(l2.data(), g2.data(), static_cast<int>(l2.size()), MPI_DOUBLE, MPI_SUM, world);
  check_finite(g2, "the contacts' rates and stresses");
  sums.from_array(g2.data());
  geo.set_profile_slope(sums.profile_slope());
  const double gammadot_wall = wall_ ? wall_column(friction::wall::kShearRate) : 0.0;
  const friction::SampleValues values =
      friction::sample_values(in, geo, sums.contacts(), sums.kinetic_all(), sums.kinetic_slab(), gammadot_wall);
  stats_.add(values, geo.detached);
  run_samples_ += 1;
  if (in.gran_walls.n_entries > 0) {
    if (run_entries_ == 0) run_first_entry_ = update->ntimestep;
    run_entries_ += in.gran_walls.n_entries;
    run_entry_energy_ += in.gran_walls.entry * sample_event_time_;
  }
  run_phi_sum_ += values.column[friction::diss::kPhi];
  run_top_touched_ += geo.top_touched ? 1 : 0;
  run_bottom_touched_ += geo.bottom_touched ? 1 : 0;
  if (args_.profile_bins > 0) {
    stats_.profile.add_sample(sums.profile_raw(), geo);
    stats_.profile.columns(array, profile_at_);  // current at every step (the sampler marks it so)
  }
  if (check_pending_) {
    check_pending_ = false;
    check_forces();
  }
  sample_time_ += MPI_Wtime() - t0;
}

void ComputeDissipation::check_finite(const std::vector<double>& sums, const char* what) const {
  for (double x : sums)
    if (!std::isfinite(x))
      fail("non-finite sums of " + std::string(what) + " at step " + std::to_string(update->ntimestep) +
           ": numerical blow-up (check the timestep)");
}
