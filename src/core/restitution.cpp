#include "restitution.h"

#include <cmath>
#include <string>

#include "arg_error.h"
#include "arg_parse.h"
#include "contact_law.h"
#include "layer_geometry.h"

namespace friction {

namespace {
// Mass of a sphere of diameter d, rho pi d^3 / 6, in this order of operations
// (rho sphere_volume(d / 2) rounds differently; the results stay as they were).
double sphere_mass(double rho, double d) { return rho * kPi / 6.0 * d * d * d; }
}  // namespace

bool stiffness_law(NormalLaw law) { return law == NormalLaw::kHertzStiffness || law == NormalLaw::kHookeStiffness; }

ContactLaw collision_law(const CollisionSetup& s) {
  ContactLaw p;
  p.normal = s.law;
  p.k_n = s.k_n;
  p.gamma_n = s.gamma_n;
  p.y_eff = s.y_eff;
  p.beta = restitution_beta(s.restitution);
  p.log_e = std::log(s.restitution);
  p.char_vel = s.char_vel;
  p.limit_force = s.limit_force;
  return p;
}

namespace {

struct Pair {
  double reff, mi, mj, meff;
};
Pair pair_of(const CollisionSetup& s) {
  const double ri = 0.5 * s.d_i, rj = 0.5 * s.d_j;
  const double mi = sphere_mass(s.rho, s.d_i), mj = sphere_mass(s.rho, s.d_j);
  return {ri * rj / (ri + rj), mi, mj, mi * mj / (mi + mj)};
}

void check_setup(const CollisionSetup& s) {
  require_positive(s.d_i, "d_i");
  require_positive(s.d_j, "d_j");
  require_positive(s.rho, "rho");
  require_positive(s.dt, "dt");
  if (stiffness_law(s.law)) {
    require_positive(s.k_n, "k_n");
    if (!(s.gamma_n >= 0.0) || !std::isfinite(s.gamma_n)) throw ArgError("gamma_n", "must be >= 0");
  } else {
    require_positive(s.y_eff, "y_eff");
    if (!(s.restitution > 0.0 && s.restitution <= 1.0)) throw ArgError("restitution", "must be in (0, 1]");
    if (s.law == NormalLaw::kHooke) require_positive(s.char_vel, "char_vel");
  }
  if (!(s.gap >= 0.0) || !std::isfinite(s.gap)) throw ArgError("gap", "must be >= 0");
}

}  // namespace

CollisionResult head_on_collision(const CollisionSetup& s, double v) {
  check_setup(s);
  require_positive(v, "v");
  const ContactLaw p = collision_law(s);
  ContactInput in;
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
    const ContactForcePass c = contact_force_pass(in, p);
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

CollisionSetup damping_for_restitution(CollisionSetup s, double v, double e_target) {
  // stiffness laws: e falls with gamma_n from e(0); hertz, hooke: e rises with
  // the restitution parameter up to e(1)
  const bool stiff = stiffness_law(s.law);
  double& x = stiff ? s.gamma_n : s.restitution;
  x = stiff ? 0.0 : 1.0;
  const double e_max = head_on_collision(s, v).e;
  if (!(e_target > 0.0 && e_target < e_max))
    throw ArgError("e", "target restitution must be in (0, " + std::to_string(e_max) + ")");
  // "lo" is the weak-damping end (e > e_target), "hi" the strong one
  double lo = x, hi = 0.0;
  if (stiff) {
    // Bracket: grow gamma_n until e < e_target. gamma* = gamma_n d^2
    // sqrt(rho/k_n) ~ 1 is strong damping for hertz/stiffness: start there.
    const double dred = s.d_i * s.d_j / (s.d_i + s.d_j) * 2.0;
    hi = s.law == NormalLaw::kHertzStiffness ? std::sqrt(s.k_n / s.rho) / (dred * dred)
                                             : std::sqrt(s.k_n / pair_of(s).meff);
    for (int k = 0; k < 200; ++k) {
      x = hi;
      if (head_on_collision(s, v).e < e_target) break;
      lo = hi;
      hi *= 2.0;
    }
  } else {
    hi = 1e-3 * e_target;  // e ~ restitution for these laws
    x = hi;
    while (head_on_collision(s, v).e > e_target && hi > 1e-12) x = hi *= 1e-3;
  }
  for (int k = 0; k < 200 && std::fabs(hi - lo) > 1e-12 * std::fmax(hi, lo); ++k) {
    x = 0.5 * (lo + hi);
    const double e = head_on_collision(s, v).e;
    if (std::fabs(e - e_target) < 1e-10 * e_target) return s;
    (e > e_target ? lo : hi) = x;
  }
  x = 0.5 * (lo + hi);
  return s;
}

double gamma_n_for_restitution(CollisionSetup s, double v, double e_target) {
  return damping_for_restitution(s, v, e_target).gamma_n;
}

double elastic_constant(const CollisionSetup& s) {
  const Pair q = pair_of(s);
  switch (s.law) {
    case NormalLaw::kHertzStiffness: return s.k_n * std::sqrt(q.reff);
    case NormalLaw::kHertz: return 4. / 3. * s.y_eff * std::sqrt(q.reff);
    case NormalLaw::kHooke:
    case NormalLaw::kHookeHysteresis:  // its loading stiffness (the time-step advice's)
      return hooke_coefficients(s.y_eff, 0.0, s.char_vel, false, 1.0, q.reff, q.meff).kn;
    case NormalLaw::kHookeStiffness: break;
  }
  return s.k_n;
}

double collision_max_overlap(const CollisionSetup& s, double v) {
  const double meff = pair_of(s).meff, K = elastic_constant(s);
  // meff x'' = -K x^(3/2) (Hertz) or -K x (Hooke)
  if (normal_law_exponent(s.law) == 1.0) return v * std::sqrt(meff / K);
  const double v2 = v * v;
  if (std::isnormal(v2) && std::isfinite(5.0 * meff * v2)) return std::pow(5.0 * meff * v2 / (4.0 * K), 0.4);
  // v^2 over- or underflows (v beyond ~1e154 or below ~1e-154): the same in two factors
  return std::pow(5.0 * meff / (4.0 * K), 0.4) * std::pow(v, 0.8);
}

double collision_time(const CollisionSetup& s, double v) {
  if (normal_law_exponent(s.law) == 1.0) return kPi * std::sqrt(pair_of(s).meff / elastic_constant(s));
  // t = 2 (x_max / v) int_0^1 du / sqrt(1 - u^(5/2)) = 2 (x_max / v) (2/5) B(2/5, 1/2).
  const double x_max = collision_max_overlap(s, v);
  const double beta = std::tgamma(0.4) * std::sqrt(kPi) / std::tgamma(0.9);
  return 2.0 * (x_max / v) * 0.4 * beta;
}

const char* collision_time_name(NormalLaw law) { return normal_law_exponent(law) == 1.0 ? "Hooke" : "Hertz"; }

}  // namespace friction
