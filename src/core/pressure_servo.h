// The constant-pressure servo of fix pressure/wall, engine-independent.
//
// The servo wall is a rigid piston of mass M (default: the mass of its grains),
// pushed towards the grains by the target pressure P over the wall area A, and
// damped by a dashpot C:
//
//     M dv/dt = F - P A - C v          (y axis; v > 0 opens the gap)
//
// F is the y force the grains exert on the wall (> 0 when they push it out).
// In a steady state <dv/dt> = 0 and <v> = 0, so the time-averaged F/A equals P
// exactly, whatever M and C: they only set how fast and how smoothly the wall
// follows dilation. Defaults come from the pressure time scale
// t_P = d sqrt(rho/P): C = zeta * A * sqrt(rho P), the impedance at which a
// stress excess of P moves the wall at the pressure velocity sqrt(P/rho)
// (zeta = 1 by default); the piston then relaxes in M/C, of order t_P for a
// wall a grain or two thick.
//
// Time stepping is velocity Verlet, as LIGGGHTS' nve: a half kick and a drift
// before the force pass, a half kick after it. The dashpot is explicit in the
// first half kick and implicit in the second: over a step it is the
// trapezoidal rule, v -> v (1 - a) / (1 + a) with a = C dt / (2 M). That never
// grows, but for a > 1 it flips the sign of v every step, and the explicit
// first half kick drifts the wall by about a v dt: the wall then no longer
// follows the dashpot it was given. servo_check() refuses such a piston.
#pragma once

#include <string>

namespace friction {

struct ServoParams {
  double mass = 0.0;     // piston mass M [mass], > 0
  double damping = 0.0;  // dashpot C [mass/time], >= 0
  double area = 0.0;     // wall area A [length^2], > 0
};

struct ServoState {
  double velocity = 0.0;      // v [length/time], full step
  double acceleration = 0.0;  // dv/dt from the last force pass [length/time^2]
};

// C = zeta * A * sqrt(rho * P): rho grain density [mass/length^3], P [force/area].
double default_servo_damping(double zeta, double area, double rho, double pressure);

// a = C dt / (2 M): the dashpot's share of a half step (see the scheme above).
inline constexpr double kMaxServoDampingStep = 1.0;
double servo_damping_step(const ServoParams& p, double dt);
// "" if the piston is resolved by the time step (a <= 1 and finite), else why
// not, in the terms of the keyword that set it (`zeta` or `mass`).
std::string servo_check(const ServoParams& p, double dt, const char* keyword);

class PistonServo {
 public:
  PistonServo() = default;
  PistonServo(const ServoParams& params, const ServoState& state);

  // First half kick and drift; returns the displacement over dt and leaves the
  // half-step velocity in velocity().
  double drift(double dt);
  // Second half kick from the new force F (grains on wall, +y) and target P.
  void kick(double dt, double force, double pressure);

  double velocity() const { return state_.velocity; }
  const ServoState& state() const { return state_; }
  const ServoParams& params() const { return params_; }
  void set_state(const ServoState& s) { state_ = s; }
  void set_damping(double c) { params_.damping = c; }
  void set_area(double a) { params_.area = a; }  // the box changed (fix deform in x or z)

 private:
  ServoParams params_;
  ServoState state_;
};

}  // namespace friction
