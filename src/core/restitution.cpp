#include "restitution.h"

#include <cmath>
#include <string>

#include "arg_error.h"
#include "arg_parse.h"
#include "hertz_history_contact.h"
#include "layer_geometry.h"

namespace friction {

namespace {
// Mass of a sphere of diameter d, rho pi d^3 / 6, in this order of operations
// (rho sphere_volume(d / 2) rounds differently; the results stay as they were).
double sphere_mass(double rho, double d) { return rho * kPi / 6.0 * d * d * d; }
}  // namespace

CollisionResult head_on_collision(const CollisionSetup& s, double v) {
  require_positive(s.d_i, "d_i");
  require_positive(s.d_j, "d_j");
  require_positive(s.rho, "rho");
  require_positive(s.k_n, "k_n");
  require_positive(s.dt, "dt");
  require_positive(v, "v");
  if (!(s.gamma_n >= 0.0) || !std::isfinite(s.gamma_n)) throw ArgError("gamma_n", "must be >= 0");
  if (!(s.gap >= 0.0) || !std::isfinite(s.gap)) throw ArgError("gap", "must be >= 0");

  HertzHistoryParams p;
  p.k_n = s.k_n;
  p.gamma_n = s.gamma_n;
  p.limit_force = s.limit_force;
  HertzContactInput in;
  in.radi = 0.5 * s.d_i;
  in.radj = 0.5 * s.d_j;
  in.mi = sphere_mass(s.rho, s.d_i);
  in.mj = sphere_mass(s.rho, s.d_j);

  // Centre of mass at rest; i at x_i < x_j. Force on i along en = (x_i - x_j)/r = -x.
  double xi = -(in.radi + 0.5 * s.gap), xj = in.radj + 0.5 * s.gap;
  double vi = 0.5 * v, vj = -0.5 * v;
  double fi = 0.0;  // x force on i; j gets -fi (no force before contact)
  CollisionResult out;
  bool touched = false;
  const double dt = s.dt;
  for (long step = 0; step < kMaxCollisionSteps; ++step) {
    vi += 0.5 * dt * fi / in.mi;
    vj -= 0.5 * dt * fi / in.mj;
    xi += dt * vi;
    xj += dt * vj;
    in.delta[0] = xi - xj;
    in.v_i[0] = vi;
    in.v_j[0] = vj;
    const HertzForcePass c = hertz_history_force_pass(in, p);
    double f[3];
    total_force(c, f);  // 0 out of contact
    fi = f[0];
    if (c.in_contact) {
      touched = true;
      ++out.contact_steps;
      if (c.deltan > out.max_overlap) out.max_overlap = c.deltan;
    }
    vi += 0.5 * dt * fi / in.mi;
    vj -= 0.5 * dt * fi / in.mj;
    if (touched && !c.in_contact) {
      out.e = (vj - vi) / v;
      out.contact_time = out.contact_steps * dt;
      return out;
    }
  }
  throw ArgError("dt", "the grains did not separate within 1e7 steps");
}

double gamma_n_for_restitution(CollisionSetup s, double v, double e_target) {
  s.gamma_n = 0.0;
  const double e_max = head_on_collision(s, v).e;
  if (!(e_target > 0.0 && e_target < e_max))
    throw ArgError("e", "target restitution must be in (0, " + std::to_string(e_max) + ")");
  // Bracket: grow gamma_n until e < e_target (e falls monotonically with gamma_n).
  // gamma* = gamma_n d^2 sqrt(rho/k_n) ~ 1 is strong damping: start there.
  const double dred = s.d_i * s.d_j / (s.d_i + s.d_j) * 2.0;
  const double meff_scale = std::sqrt(s.k_n / s.rho) / (dred * dred);
  double lo = 0.0, hi = meff_scale;
  for (int k = 0; k < 200; ++k) {
    s.gamma_n = hi;
    if (head_on_collision(s, v).e < e_target) break;
    lo = hi;
    hi *= 2.0;
  }
  for (int k = 0; k < 200 && (hi - lo) > 1e-12 * hi; ++k) {
    s.gamma_n = 0.5 * (lo + hi);
    const double e = head_on_collision(s, v).e;
    if (std::fabs(e - e_target) < 1e-10 * e_target) return s.gamma_n;
    (e > e_target ? lo : hi) = s.gamma_n;
  }
  return 0.5 * (lo + hi);
}

double hertz_max_overlap(const CollisionSetup& s, double v) {
  const double ri = 0.5 * s.d_i, rj = 0.5 * s.d_j;
  const double reff = ri * rj / (ri + rj);
  const double mi = sphere_mass(s.rho, s.d_i);
  const double mj = sphere_mass(s.rho, s.d_j);
  const double meff = mi * mj / (mi + mj);
  // meff x'' = -K x^(3/2) with K = k_n sqrt(reff)
  const double K = s.k_n * std::sqrt(reff);
  return std::pow(5.0 * meff * v * v / (4.0 * K), 0.4);
}

double hertz_contact_time(const CollisionSetup& s, double v) {
  // t = 2 (x_max / v) int_0^1 du / sqrt(1 - u^(5/2)) = 2 (x_max / v) (2/5) B(2/5, 1/2).
  const double x_max = hertz_max_overlap(s, v);
  const double beta = std::tgamma(0.4) * std::sqrt(kPi) / std::tgamma(0.9);
  return 2.0 * (x_max / v) * 0.4 * beta;
}

}  // namespace friction
