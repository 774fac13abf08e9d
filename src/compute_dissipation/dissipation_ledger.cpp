// compute dissipation, keyword ledger: the every-step energy ledger. The
// engine books each real force pass's contact powers (LIGGGHTS: the wrapper
// contact models of src/liggghts/ledger_models_liggghts.h, in the pass's own
// state x(t+dt), v(t+dt/2)); here they are taken at every step (the sampler
// fix's post_force), multiplied by dt and added up, with the work of gravity
// over the same half-step velocities, dt m g.v(t+dt/2) = m g.(x(t+dt) - x(t))
// (velocity Verlet), which is exactly the drop of the potential energy. The
// kinetic energy is the full-step one at the end of a step, the elastic
// energy the last pass's. The powers are those of x(t+dt), v(t+dt/2) held
// over the step: the residual of the closure is O(dt) per unit time
// (docs/compute-dissipation.md "Energy ledger").
#include <mpi.h>

#include <cmath>
#include <cstring>
#include <string>

#include "atom.h"
#include "comm.h"
#include "fix.h"
#include "group.h"
#include "modify.h"
#include "update.h"

#include "compute_dissipation/compute_dissipation.h"
#include "core/columns.h"
#include "core/output_layout.h"

using namespace LAMMPS_NS;

namespace {
// LedgerStep's order (src/liggghts/ledger_liggghts.h): gn, gamma_t, gs_act,
// gs_paper, stick, elastic, contacts, sliding, booked, elastic_booked
constexpr int kStepValues = 10;
constexpr int kElastic = 5;
constexpr int kRecordValues = 12;  // the restart record: see ledger_to_array
}  // namespace

void ComputeDissipation::ledger_init() {
  if (!args_.ledger) return;
  const std::string problem = seam_->ledger_problem(messages());
  if (!problem.empty()) fail("keyword 'ledger' of compute " + std::string(id) + ": " + problem);
  for (int k = 0; k < modify->ncompute; ++k) {
    auto* other = dynamic_cast<ComputeDissipation*>(modify->compute[k]);
    if (other && other != this && other->args_.ledger)
      fail("keyword 'ledger': compute " + std::string(other->id) + " keeps the ledger already (one per run: the "
           "engine books one set of sums)");
  }
  ledger_gravity_.clear();
  for (int k = 0; k < modify->nfix; ++k)
    if (std::strcmp(modify->fix[k]->style, "gravity") == 0)
      ledger_gravity_.emplace_back(modify->fix[k], modify->fix[k]->groupbit);
  seam_->ledger_enable(true);  // before the set-up's force pass
}

double ComputeDissipation::kinetic_all() const {
  double local = 0.0;
  const double *rmass = atom->rmass, *radius = atom->radius;
  double **v = atom->v, **omega = atom->omega;
  for (int i = 0; i < atom->nlocal; ++i) {
    const double m = rmass[i];
    const double inertia = 0.4 * m * radius[i] * radius[i];  // solid sphere
    local += 0.5 * m * (v[i][0] * v[i][0] + v[i][1] * v[i][1] + v[i][2] * v[i][2]) +
             0.5 * inertia * (omega[i][0] * omega[i][0] + omega[i][1] * omega[i][1] + omega[i][2] * omega[i][2]);
  }
  double all = 0.0;
  MPI_Allreduce(&local, &all, 1, MPI_DOUBLE, MPI_SUM, world);
  return all;
}

void ComputeDissipation::ledger_start() {
  double el = 0.0;
  MPI_Allreduce(&ledger_.elastic, &el, 1, MPI_DOUBLE, MPI_SUM, world);
  ledger_.elastic0 = el;
  ledger_.kinetic0 = kinetic_all();
  ledger_.begun = true;
  ledger_.start_due = false;
  ledger_.start_step = static_cast<double>(update->ntimestep);
  ledger_.steps = 0.0;
  for (double& c : ledger_.cum) c = 0.0;
  ledger_.gravity = 0.0;
}

void ComputeDissipation::ledger_setup() {
  double s[kStepValues];
  seam_->ledger_take(s);  // the set-up pass: its elastic energy only (it updates no history)
  ledger_.elastic = s[kElastic];  // 0 on a rank without contacts
  if (!ledger_.begun && update->ntimestep >= args_.start) ledger_start();
}

void ComputeDissipation::ledger_after_force() {
  double s[kStepValues];
  seam_->ledger_take(s);
  ledger_.elastic = s[kElastic];  // 0 on a rank that booked no contact
  if (!ledger_.begun) {
    if (update->ntimestep == args_.start) ledger_.start_due = true;  // the baseline at this step's end
    return;
  }
  const double dt = update->dt;
  for (int k = 0; k < 5; ++k) {
    ledger_.rates[k] = s[k];
    ledger_.cum[k] += s[k] * dt;
  }
  // gravity: m g . v(t+dt/2) dt = m g . (x(t+dt) - x(t))
  double g[3];
  const double* rmass = atom->rmass;
  double** v = atom->v;
  const int* mask = atom->mask;
  for (const auto& fg : ledger_gravity_) {
    if (!seam_->gravity_of(fg.first, g)) continue;
    double p = 0.0;
    for (int i = 0; i < atom->nlocal; ++i)
      if (mask[i] & fg.second) p += rmass[i] * (g[0] * v[i][0] + g[1] * v[i][1] + g[2] * v[i][2]);
    ledger_.gravity += p * dt;
  }
  ledger_.steps += 1.0;
}

void ComputeDissipation::ledger_end_of_step() {
  if (ledger_.start_due) ledger_start();
}

void ComputeDissipation::ledger_sample_check() {
  // the sample pass's contacts (each once over the ranks), their forces re-evaluated by the
  // compute's own law, with the velocities of this force pass (post_force: v(t+dt/2), which
  // the engine's ghost communication of this step gave the ghosts too)
  for (double& f : ledger_fp_local_) f = 0.0;
  double **v = atom->v, **omega = atom->omega;
  for (const StoredContact& sc : stored_) {
    const friction::ContactRates r = friction::contact_rates(sc.forces, v[sc.i], v[sc.j], omega[sc.i], omega[sc.j]);
    ledger_fp_local_[0] += r.gamma_n;
    ledger_fp_local_[1] += r.gamma_t_damp;
    ledger_fp_local_[2] += r.gamma_s_actual;
    ledger_fp_local_[3] += r.sticking_spring_power;
  }
}

void ComputeDissipation::ledger_fill(double* full) const {
  using namespace friction::diss;
  const VectorLayout& at = vector_layout();
  const int first = kCumGn, last = kFpStickPower;
  if (!args_.ledger) {
    for (int k = first; k <= last; ++k) full[at.extra_at[k]] = std::nan("");
    return;
  }
  // local sums, reduced: cum (5), gravity, rates (5), elastic
  double local[12], all[12];
  for (int k = 0; k < 5; ++k) {
    local[k] = ledger_.cum[k];
    local[6 + k] = ledger_.rates[k];
  }
  local[5] = ledger_.gravity;
  local[11] = ledger_.elastic;
  MPI_Allreduce(local, all, 12, MPI_DOUBLE, MPI_SUM, world);
  const double kinetic = kinetic_all();
  auto put = [&](int key, double value) { full[at.extra_at[key]] = ledger_.begun ? value : std::nan(""); };
  const double diss = all[0] + all[1] + all[2];
  put(kCumGn, all[0]);
  put(kCumGammaT, all[1]);
  put(kCumGsAct, all[2]);
  put(kCumStick, all[4]);
  put(kCumDiss, diss);
  put(kCumWorkGravity, all[5]);
  put(kCumDKinetic, kinetic - ledger_.kinetic0);
  put(kCumDElastic, all[11] - ledger_.elastic0);
  put(kCumResidual, all[5] - diss - all[4] - (kinetic - ledger_.kinetic0) - (all[11] - ledger_.elastic0));
  put(kLedgerKinetic, kinetic);
  put(kLedgerElastic, all[11]);
  put(kLedgerStart, ledger_.start_step);
  put(kLedgerSteps, ledger_.steps);
  const bool rates = ledger_.begun && ledger_.steps > 0;
  auto rate = [&](int key, double value) { full[at.extra_at[key]] = rates ? value : std::nan(""); };
  rate(kLedgerGnRate, all[6]);
  rate(kLedgerGammaTRate, all[7]);
  rate(kLedgerGsActRate, all[8]);
  rate(kLedgerGsRate, all[9]);
  rate(kLedgerStickRate, all[10]);
  const bool sampled = stats_.samples() > 0;
  full[at.extra_at[kFpGnSum]] = sampled ? ledger_.fp[0] : std::nan("");
  full[at.extra_at[kFpGammaT]] = sampled ? ledger_.fp[1] : std::nan("");
  full[at.extra_at[kFpGsActSum]] = sampled ? ledger_.fp[2] : std::nan("");
  full[at.extra_at[kFpStickPower]] = sampled ? ledger_.fp[3] : std::nan("");
}

// {begun, start_step, steps, cum (5), gravity, kinetic0, elastic0, elastic}, the sums over the ranks
std::vector<double> ComputeDissipation::ledger_to_array() const {
  double local[7] = {ledger_.cum[0], ledger_.cum[1], ledger_.cum[2], ledger_.cum[3], ledger_.cum[4], ledger_.gravity,
                     ledger_.elastic};
  double all[7];
  MPI_Allreduce(local, all, 7, MPI_DOUBLE, MPI_SUM, world);
  return {ledger_.begun ? 1.0 : 0.0, ledger_.start_step, ledger_.steps, all[0], all[1], all[2], all[3], all[4],
          all[5], ledger_.kinetic0, ledger_.elastic0, all[6]};
}

void ComputeDissipation::ledger_from_array(const double* d, int n) {
  if (n != kRecordValues)
    fail("cannot continue the energy ledger of compute " + std::string(id) + " from the restart file: it holds " +
         std::to_string(n) + " values, this version " + std::to_string(kRecordValues));
  const bool root = comm->me == 0;  // the sums over the ranks go to one rank
  ledger_.begun = d[0] > 0.0;
  ledger_.start_due = false;
  ledger_.start_step = d[1];
  ledger_.steps = d[2];
  for (int k = 0; k < 5; ++k) ledger_.cum[k] = root ? d[3 + k] : 0.0;
  ledger_.gravity = root ? d[8] : 0.0;
  ledger_.kinetic0 = d[9];
  ledger_.elastic0 = d[10];
  for (double& r : ledger_.rates) r = 0.0;
}
