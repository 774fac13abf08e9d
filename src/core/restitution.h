// Coefficient of restitution of a binary head-on collision under one of
// LIGGGHTS' normal laws (hertz/stiffness, the default; hertz; hooke;
// hooke/stiffness), integrated exactly as LIGGGHTS integrates it: velocity
// Verlet of fix nve/sphere (half kick, drift, force at the new positions with
// the half-step velocities, half kick), the force from contact_force_pass
// (the same kernels compute dissipation uses, contact_law.h).
//
// Two spheres on the x axis, i on the left moving right at +v/2, j on the
// right moving left at -v/2 (relative impact speed v), starting `gap` apart
// (surface to surface). e = (vj - vi after separation) / v. Units: any
// consistent set (si: m, kg, s); hertz/stiffness: k_n [force/area], gamma_n
// as LIGGGHTS' "gamman" [1/(length time)] (gamma* = gamma_n d^2 sqrt(rho/k_n)
// is dimensionless); hooke/stiffness: k_n [force/length], gamma_n [1/time];
// hertz and hooke: Y* [force/area] and LIGGGHTS' coefficientRestitution (its
// damping parameter), hooke also characteristicVelocity.
#pragma once

#include "contact_law.h"

namespace friction {

struct CollisionSetup {
  NormalLaw law = NormalLaw::kHertzStiffness;
  double d_i = 0.0, d_j = 0.0;  // diameters [length]
  double rho = 0.0;             // density [mass/length^3]
  double k_n = 0.0;             // stiffness laws: LIGGGHTS "kn"
  double gamma_n = 0.0;         // stiffness laws: LIGGGHTS "gamman"
  double y_eff = 0.0;           // hertz, hooke: Y* = effective_youngs_modulus(...) [force/area]
  double restitution = 0.0;     // hertz, hooke: LIGGGHTS "coefficientRestitution", in (0, 1]
  double char_vel = 0.0;        // hooke: LIGGGHTS "characteristicVelocity" [length/time]
  double dt = 0.0;              // time step [time]
  double gap = 0.0;             // initial surface gap [length], >= 0
  bool limit_force = false;     // LIGGGHTS limitForce (off by default)
};

struct CollisionResult {
  double e = 0.0;          // coefficient of restitution
  long contact_steps = 0;  // force evaluations with overlap > 0
  double contact_time = 0.0;  // contact_steps * dt [time]
  double max_overlap = 0.0;   // [length]
};

// Most steps head_on_collision integrates before it gives up.
constexpr long kMaxCollisionSteps = 10000000;

// The law of the collision's pair (tangential history, no friction).
ContactLaw collision_law(const CollisionSetup& s);
// Whether the law is a stiffness law (k_n, gamma_n) or a material law (y_eff,
// restitution, char_vel).
bool stiffness_law(NormalLaw law);

// Throws ArgError (keyword = field name) for non-positive d, rho, dt, v, k_n
// (stiffness laws), y_eff (hertz, hooke), char_vel (hooke), negative gamma_n or
// gap, restitution outside (0, 1] (hertz, hooke), and when the grains have not
// separated after kMaxCollisionSteps steps (a dt far too small, a large gap,
// or a damping that captures them).
CollisionResult head_on_collision(const CollisionSetup& s, double v);

// The damping parameter of the law (gamma_n, or restitution for hertz and
// hooke) that gives restitution e_target at impact speed v (bisection on the
// monotone e(parameter), relative tolerance 1e-10 in e); s with it set.
// Throws ArgError for e_target outside (0, e of the undamped law).
CollisionSetup damping_for_restitution(CollisionSetup s, double v, double e_target);
// The same for the stiffness laws, returning gamma_n.
double gamma_n_for_restitution(CollisionSetup s, double v, double e_target);

// The elastic constant of the law for the two spheres: F = K deltan^(3/2)
// (Hertz laws: hertz/stiffness K = k_n sqrt(reff), hertz K = 4/3 Y* sqrt(reff))
// or F = K deltan (Hooke laws: hooke/stiffness K = k_n, hooke K = LIGGGHTS'
// kn of normal_model_hooke.h, which depends on meff, reff and char_vel).
double elastic_constant(const CollisionSetup& s);

// Elastic collision time at impact speed v: Hertz laws
// t = 3.218 (meff / K)^(2/5) v^(-1/5) (Hertz, evaluated with Euler's Beta
// function; for equal spheres of diameter d under hertz/stiffness this is
// 2.48 d sqrt(rho/k_n) (v sqrt(rho/k_n))^(-1/5)); Hooke laws pi sqrt(meff/K),
// independent of v.
double collision_time(const CollisionSetup& s, double v);
// Maximum overlap of the same elastic collision: Hertz laws
// (5 meff v^2 / (4 K))^(2/5), Hooke laws v sqrt(meff / K).
double collision_max_overlap(const CollisionSetup& s, double v);
// "Hertz" or "Hooke": the name of the collision time's law family.
const char* collision_time_name(NormalLaw law);

}  // namespace friction
