// Coefficient of restitution of a binary head-on collision under LIGGGHTS'
// hertz/stiffness normal law, integrated exactly as LIGGGHTS integrates it:
// velocity Verlet of fix nve/sphere (half kick, drift, force at the new
// positions with the half-step velocities, half kick), the force from
// hertz_history_force_pass (the same kernel compute dissipation uses).
//
// Two spheres on the x axis, i on the left moving right at +v/2, j on the
// right moving left at -v/2 (relative impact speed v), starting `gap` apart
// (surface to surface). e = (vj - vi after separation) / v. Units: any
// consistent set (si: m, kg, s); k_n [force/area], gamma_n as LIGGGHTS'
// "gamman" [1/(length time)]; gamma* = gamma_n d^2 sqrt(rho/k_n) is dimensionless.
#pragma once

namespace friction {

struct CollisionSetup {
  double d_i = 0.0, d_j = 0.0;  // diameters [length]
  double rho = 0.0;             // density [mass/length^3]
  double k_n = 0.0;             // LIGGGHTS "kn"
  double gamma_n = 0.0;         // LIGGGHTS "gamman"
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

// Throws ArgError (keyword = field name) for non-positive d, rho, k_n, dt, v,
// negative gamma_n or gap, and when the grains have not separated after
// kMaxCollisionSteps steps (a dt far too small, a large gap, or a damping
// that captures them).
CollisionResult head_on_collision(const CollisionSetup& s, double v);

// gamma_n giving restitution e_target at impact speed v (bisection on the
// monotone e(gamma_n), relative tolerance 1e-10 in e). Throws ArgError for
// e_target outside (0, e(gamma_n = 0)).
double gamma_n_for_restitution(CollisionSetup s, double v, double e_target);

// Elastic Hertz collision time of the two spheres at impact speed v: for the
// LIGGGHTS force K delta^(3/2), K = k_n sqrt(reff), the closed form is
// t = 3.218 (meff / K)^(2/5) v^(-1/5) (Hertz, evaluated with Euler's Beta
// function; for equal spheres of diameter d
// this is 2.48 d sqrt(rho/k_n) (v sqrt(rho/k_n))^(-1/5)).
double hertz_contact_time(const CollisionSetup& s, double v);

// Maximum overlap of the same elastic collision, (5 meff v^2 / (4 K))^(2/5).
double hertz_max_overlap(const CollisionSetup& s, double v);

}  // namespace friction
