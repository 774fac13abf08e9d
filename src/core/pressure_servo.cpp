#include "pressure_servo.h"

#include <cmath>

namespace friction {

double default_servo_damping(double zeta, double area, double rho, double pressure) {
  return zeta * area * std::sqrt(rho * pressure);
}

PistonServo::PistonServo(const ServoParams& params, const ServoState& state)
    : params_(params), state_(state) {}

double PistonServo::drift(double dt) {
  state_.velocity += 0.5 * dt * state_.acceleration;
  return state_.velocity * dt;
}

void PistonServo::kick(double dt, double force, double pressure) {
  const double m = params_.mass;
  const double c = params_.damping;
  const double drive = (force - pressure * params_.area) / m;  // [length/time^2]
  // v_new = v_half + dt/2 (drive - (c/m) v_new), solved for v_new.
  state_.velocity = (state_.velocity + 0.5 * dt * drive) / (1.0 + 0.5 * dt * c / m);
  state_.acceleration = drive - (c / m) * state_.velocity;
}

}  // namespace friction
