// Time-step guard for the paper's contact law: from the grains, the pressure
// and the fastest expected impact, the recommended dt and two bounds, whose
// values come from binary collisions integrated as LIGGGHTS does
// (friction-restitution): the error of the restitution e against a converged
// dt grows with dt / t_c(v), and at coarse steps the integration creates
// energy. tests/core/test_timestep_guard.cpp measures e at the bounds against
// e at t_c/500 (the errors at t_c/10 and t_c/20, and the break-down beyond
// the stability bound). The guard takes the accuracy bound
// dt <= t_c(v_max) / 10 (restitution within 0.01), recommended
// dt = t_c(v_max) / 20, and "unstable" when dt > 0.3 t_c(v_p) at the
// *slowest* relevant impact v_p = sqrt(P/rho) (the longest contact): then
// even the gentlest collisions are not resolved.
// t_c is collision_time (src/core/restitution.h) of the contact law for two
// of the smallest grains (shortest contacts) with the lowest density and the
// stiffest type pair (largest k_n or Y*).
#pragma once

#include "restitution.h"

namespace friction {

struct TimestepAdvice {
  double t_c_fast = 0.0;        // collision time at v_max [time]
  double t_c_slow = 0.0;        // collision time at v_p (0 if no v_p) [time]
  double recommended_dt = 0.0;  // t_c_fast / 20
  double accuracy_dt = 0.0;     // t_c_fast / 10
  double stability_dt = 0.0;    // 0.3 t_c_slow (0 if no v_p)
  bool coarse = false;          // dt > accuracy_dt
  bool unstable = false;        // dt > stability_dt (only with v_p > 0)
};

constexpr double kRecommendedDtFraction = 1.0 / 20.0;
constexpr double kAccuracyDtFraction = 1.0 / 10.0;
constexpr double kStabilityDtFraction = 0.3;

// d_min [length], rho_min [mass/length^3], k_n_max (LIGGGHTS "kn"), v_p and
// v_max [length/time] (v_p may be 0: no stability verdict), dt [time].
// Throws ArgError for non-positive d_min, rho_min, k_n_max, v_max, dt.
TimestepAdvice timestep_advice(double d_min, double rho_min, double k_n_max, double v_p, double v_max, double dt);
// The same for any law: `grains` gives the law, its stiffness and the two
// grains (d_i = d_j = d_min, rho = rho_min); its dt is ignored. Throws
// ArgError("impact_velocity", ...) when a speed gives no finite, positive
// collision time (a speed near the limits of double precision).
TimestepAdvice timestep_advice(const CollisionSetup& grains, double v_p, double v_max, double dt);

// The impact speeds of the advice: v_p, the slowest relevant impact (the
// longest contact, for the stability verdict; 0: none), and v_max, the
// fastest expected (for the accuracy bound), taken in this order: keyword
// impact_velocity (both); with a fix pressure/wall its pressure velocity
// sqrt(P / rho) and the walls' relative speed 2 |vx| (an upper bound of the
// relative grain speeds in the layer); under gravity sqrt(g d), the speed of
// a fall over one grain diameter (it does not vanish for a scene at rest);
// else twice the fastest grain of the group (0 at rest: then no advice).
// Speeds [length/time], P [force/area], rho [mass/length^3], g [length/time^2].
struct ImpactScene {
  double keyword = 0.0;  // impact_velocity; 0: not given
  bool wall = false;     // a fix pressure/wall (keyword wall)
  double pressure = 0.0, wall_vx = 0.0;
  double rho_min = 0.0, d_min = 0.0;
  double gravity = 0.0;        // |g| of the fix gravity styles; 0: none
  double fastest_grain = 0.0;  // |v| of the group's fastest grain
};
struct ImpactSpeeds {
  double v_p = 0.0, v_max = 0.0;
  const char* source = "";  // which rule gave v_max, for the printed advice
};
ImpactSpeeds impact_speeds(const ImpactScene& scene);

}  // namespace friction
