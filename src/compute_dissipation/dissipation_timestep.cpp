// compute dissipation: the time-step advice printed at every run start
// (the bounds are src/core/timestep_guard.h's).
#include <mpi.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <string>

#include "atom.h"
#include "comm.h"
#include "error.h"
#include "fix.h"
#include "modify.h"
#include "update.h"

#include "compute_dissipation/compute_dissipation.h"
#include "core/arg_error.h"
#include "core/columns.h"
#include "core/layer_geometry.h"
#include "core/timestep_guard.h"

using namespace LAMMPS_NS;

bool ComputeDissipation::check_timestep() {
  // the wall fix's target pressure is set in its setup(): not yet if it comes after the sampler
  if (wall_ && !(wall_column(friction::wall::kTarget) > 0.0)) return false;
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
  // the stiffest type pair (the seam's init_contact_law): largest k_n (stiffness laws) or Y* (hertz, hooke)
  friction::CollisionSetup grains = law_.stiffest_pair;
  const bool stiffness_law = friction::stiffness_law(grains.law);
  const double kn = stiffness_law ? grains.k_n : grains.y_eff;
  // the impact speeds (src/core/timestep_guard.h's rule)
  friction::ImpactScene scene;
  scene.keyword = args_.impact_velocity;
  scene.wall = wall_ != nullptr;
  if (wall_) {
    scene.pressure = wall_column(friction::wall::kTarget);
    scene.wall_vx = wall_column(friction::wall::kVxTop);
  }
  scene.rho_min = g[1];
  scene.d_min = 2.0 * g[0];
  scene.gravity = gravity_magnitude();
  scene.fastest_grain = vmax_group;
  const friction::ImpactSpeeds speeds = friction::impact_speeds(scene);
  const double v_p = speeds.v_p, v_max = speeds.v_max;
  const std::string source = speeds.source;
  if (!(v_max > 0.0) || !(kn > 0.0) || g[0] >= 1e300) {  // nothing moves yet: no velocity scale
    if (comm->me == 0 && kn > 0.0) {
      const char* line = "compute dissipation: no time-step advice: the grains are at rest and there is no wall "
                         "fix and no gravity to give an impact speed (keyword impact_velocity gives one)";
      if (screen) std::fprintf(screen, "%s\n", line);
      if (logfile) std::fprintf(logfile, "%s\n", line);
    }
    return true;
  }
  friction::TimestepAdvice a;
  try {
    grains.d_i = grains.d_j = 2.0 * g[0];
    grains.rho = g[1];
    a = friction::timestep_advice(grains, v_p, v_max, update->dt);
  } catch (const friction::ArgError& e) {
    if (e.keyword() == "impact_velocity" && args_.impact_velocity > 0.0) fail(e.what());
    return true;  // degenerate state (e.g. dt = 0): nothing to advise
  }
  char buf[512];
  std::snprintf(buf, sizeof(buf),
                "compute dissipation: dt %.4g = t_c/%.1f, t_c %.4g the %s collision time of the smallest grains "
                "(d %.4g, %s %.4g, %s) at the fastest expected impact %.4g (%s); recommended dt <= %.4g (t_c/20)",
                update->dt, a.t_c_fast / update->dt, a.t_c_fast, friction::collision_time_name(grains.law),
                2.0 * g[0], stiffness_law ? "k_n" : "Y*", kn, law_.name.c_str(), v_max, source.c_str(),
                a.recommended_dt);
  if (comm->me == 0) {
    if (screen) std::fprintf(screen, "%s\n", buf);
    if (logfile) std::fprintf(logfile, "%s\n", buf);
  }
  if (a.unstable) {
    std::snprintf(buf, sizeof(buf),
                  "the timestep (command 'timestep') %.4g is beyond the stability of velocity Verlet for this "
                  "contact law: above 0.3 t_c = %.4g at the slowest expected impact %.4g collisions create energy; use "
                  "dt <= %.4g%s", update->dt, a.stability_dt, v_p, a.recommended_dt,
                  args_.timestep_error ? "" : " (keyword timestep_check error makes this an ERROR)");
    if (args_.timestep_error) fail(buf);
    warn(buf);
  }
  if (a.coarse) {
    std::snprintf(buf, sizeof(buf),
                  "compute dissipation: the timestep %.4g is coarser than t_c/10 = %.4g at the fastest expected "
                  "impact: binary-collision restitution is off by more than 0.01 (docs/timestep-guard.md)",
                  update->dt, a.accuracy_dt);
    error->warning(FLERR, buf);
  }
  return true;
}

double ComputeDissipation::gravity_magnitude() const {
  double largest = 0.0;
  for (int k = 0; k < modify->nfix; ++k) {
    double g[3] = {0.0, 0.0, 0.0};
    if (std::strcmp(modify->fix[k]->style, "gravity") != 0 || !seam_->gravity_of(modify->fix[k], g)) continue;
    largest = std::max(largest, std::sqrt(g[0] * g[0] + g[1] * g[1] + g[2] * g[2]));
  }
  return largest;
}
