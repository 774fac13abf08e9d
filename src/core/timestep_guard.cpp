#include "timestep_guard.h"

#include <algorithm>
#include <cmath>

#include <string>

#include "arg_error.h"
#include "arg_parse.h"
#include "restitution.h"

namespace friction {

TimestepAdvice timestep_advice(double d_min, double rho_min, double k_n_max, double v_p, double v_max, double dt) {
  require_positive(k_n_max, "k_n_max");
  CollisionSetup s;
  s.d_i = s.d_j = d_min;
  s.rho = rho_min;
  s.k_n = k_n_max;
  return timestep_advice(s, v_p, v_max, dt);
}

TimestepAdvice timestep_advice(const CollisionSetup& s, double v_p, double v_max, double dt) {
  require_positive(s.d_i, "d_min");
  require_positive(s.rho, "rho_min");
  require_positive(stiffness_law(s.law) ? s.k_n : s.y_eff, "k_n_max");
  require_positive(v_max, "v_max");
  require_positive(dt, "dt");
  TimestepAdvice a;
  auto finite_time = [&](double v) {
    const double t = collision_time(s, v);
    if (!(t > 0.0) || !std::isfinite(t))
      throw ArgError("impact_velocity", "an impact speed of " + std::to_string(v) +
                                            " gives no finite collision time; give a physical speed");
    return t;
  };
  a.t_c_fast = finite_time(std::max(v_max, v_p));
  a.recommended_dt = kRecommendedDtFraction * a.t_c_fast;
  a.accuracy_dt = kAccuracyDtFraction * a.t_c_fast;
  a.coarse = dt > a.accuracy_dt;
  if (v_p > 0.0 && std::isfinite(v_p)) {
    a.t_c_slow = finite_time(v_p);
    a.stability_dt = kStabilityDtFraction * a.t_c_slow;
    a.unstable = dt > a.stability_dt;
  }
  return a;
}

ImpactSpeeds impact_speeds(const ImpactScene& s) {
  ImpactSpeeds out{0.0, 2.0 * s.fastest_grain, "twice the fastest grain of the group"};
  if (s.keyword > 0.0) {
    out = {s.keyword, s.keyword, "keyword impact_velocity"};
  } else if (s.wall) {
    out.v_p = s.rho_min > 0.0 ? std::sqrt(std::max(0.0, s.pressure) / s.rho_min) : 0.0;
    const double v_walls = 2.0 * std::fabs(s.wall_vx);
    out.v_max = std::max(out.v_p, v_walls);
    out.source = v_walls > out.v_p ? "the walls' relative speed 2|vx|" : "the pressure velocity sqrt(P/rho)";
  } else if (s.gravity > 0.0) {
    out.v_p = std::sqrt(s.gravity * s.d_min);
    if (out.v_p >= out.v_max) {
      out.v_max = out.v_p;
      out.source = "sqrt(g d) under gravity";
    }
  }
  return out;
}

}  // namespace friction
