#include "pressure_servo.h"

#include <cmath>
#include <cstdio>

namespace friction {

double default_servo_damping(double zeta, double area, double rho, double pressure) {
  return zeta * area * std::sqrt(rho * pressure);
}

double servo_damping_step(const ServoParams& p, double dt) { return p.damping * dt / (2.0 * p.mass); }

std::string servo_check(const ServoParams& p, double dt, const char* keyword) {
  const double a = servo_damping_step(p, dt);
  if (std::isfinite(a) && a <= kMaxServoDampingStep && p.mass > 0.0 && std::isfinite(p.mass)) return "";
  const bool mass = std::string(keyword) == "mass";
  char buf[400];
  std::snprintf(buf, sizeof buf,
                "keyword '%s': the piston's dashpot relaxes in M/C = %g, within half a time step (dt %g: C dt / (2 M) "
                "= %g, must be <= 1; piston mass M %g, dashpot C %g): the servo cannot follow it; take a %s %s or a "
                "smaller timestep",
                keyword, p.mass / p.damping, dt, a, p.mass, p.damping, mass ? "larger" : "smaller", keyword);
  return buf;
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
