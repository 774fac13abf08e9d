#include "timestep_guard.h"

#include <algorithm>
#include <cmath>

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
  a.t_c_fast = collision_time(s, std::max(v_max, v_p));
  a.recommended_dt = kRecommendedDtFraction * a.t_c_fast;
  a.accuracy_dt = kAccuracyDtFraction * a.t_c_fast;
  a.coarse = dt > a.accuracy_dt;
  if (v_p > 0.0 && std::isfinite(v_p)) {
    a.t_c_slow = collision_time(s, v_p);
    a.stability_dt = kStabilityDtFraction * a.t_c_slow;
    a.unstable = dt > a.stability_dt;
  }
  return a;
}

}  // namespace friction
