// compute dissipation: the time-step advice printed at every run start
// (the bounds are src/core/timestep_guard.h's).
#include <mpi.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "atom.h"
#include "comm.h"
#include "error.h"
#include "fix.h"
#include "update.h"

#include "compute_dissipation/compute_dissipation.h"
#include "core/arg_error.h"
#include "core/columns.h"
#include "core/layer_geometry.h"
#include "core/timestep_guard.h"

using namespace LAMMPS_NS;

bool ComputeDissipation::check_timestep() {
  // the wall fix's target pressure is set in its setup(): not yet if it comes after the sampler
  if (wall_ && !(wall_->compute_vector(friction::wall::kTarget) > 0.0)) return false;
  // smallest grains, lowest density (shortest contacts), stiffest type pair
  double lo[2] = {1e300, 1e300}, vmax_local = 0.0;
  const int nlocal = atom->nlocal;
  for (int i = 0; i < nlocal; ++i) {
    const double r = atom->radius[i];
    if (!(r > 0.0)) continue;
    lo[0] = std::min(lo[0], r);
    lo[1] = std::min(lo[1], atom->rmass[i] / friction::sphere_volume(r));
    if (atom->mask[i] & groupbit)
      vmax_local = std::max(vmax_local, std::sqrt(atom->v[i][0] * atom->v[i][0] + atom->v[i][1] * atom->v[i][1] +
                                                  atom->v[i][2] * atom->v[i][2]));
  }
  double g[2], vmax_group = 0.0;
  MPI_Allreduce(lo, g, 2, MPI_DOUBLE, MPI_MIN, world);
  MPI_Allreduce(&vmax_local, &vmax_group, 1, MPI_DOUBLE, MPI_MAX, world);
  double kn = 0.0;
  for (const friction::HertzHistoryParams& p : params_) kn = std::max(kn, p.k_n / p.nktv2p);
  // impact speeds: sqrt(P/rho) (the wall's set pressure) and the walls' relative
  // speed 2|vx|, an upper bound of relative grain speeds in the layer; without a
  // wall fix, twice the fastest grain of the group
  double v_p = 0.0, v_max = 2.0 * vmax_group;
  if (wall_) {
    v_p = std::sqrt(std::max(0.0, wall_->compute_vector(friction::wall::kTarget)) / g[1]);
    v_max = std::max(v_p, 2.0 * std::fabs(wall_->compute_vector(friction::wall::kVxTop)));
  }
  if (!(v_max > 0.0) || !(kn > 0.0) || g[0] >= 1e300) return true;  // nothing moves yet: no velocity scale
  friction::TimestepAdvice a;
  try {
    a = friction::timestep_advice(2.0 * g[0], g[1], kn, v_p, v_max, update->dt);
  } catch (const friction::ArgError& e) {
    return true;  // degenerate state (e.g. dt = 0): nothing to advise
  }
  char buf[512];
  std::snprintf(buf, sizeof(buf),
                "compute dissipation: dt %.4g = t_c/%.1f, t_c %.4g the Hertz collision time of the smallest grains "
                "(d %.4g, k_n %.4g) at the fastest expected impact %.4g; recommended dt <= %.4g (t_c/20)",
                update->dt, a.t_c_fast / update->dt, a.t_c_fast, 2.0 * g[0], kn, v_max, a.recommended_dt);
  if (comm->me == 0) {
    if (screen) std::fprintf(screen, "%s\n", buf);
    if (logfile) std::fprintf(logfile, "%s\n", buf);
  }
  if (a.unstable) {
    std::snprintf(buf, sizeof(buf),
                  "the timestep (command 'timestep') %.4g is beyond the stability of velocity Verlet for this "
                  "contact law: above 0.3 t_c = %.4g at the pressure velocity %.4g collisions create energy; use "
                  "dt <= %.4g", update->dt, a.stability_dt, v_p, a.recommended_dt);
    fail(buf);
  }
  if (a.coarse) {
    std::snprintf(buf, sizeof(buf),
                  "compute dissipation: the timestep %.4g is coarser than t_c/10 = %.4g at the fastest expected "
                  "impact: binary-collision restitution is off by more than 0.01 (README, time-step guard)",
                  update->dt, a.accuracy_dt);
    error->warning(FLERR, buf);
  }
  return true;
}
