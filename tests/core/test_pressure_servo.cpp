// The piston servo against closed forms of the damped piston
//   M dv/dt = F - P A - C v.
#include <gtest/gtest.h>

#include <cmath>

#include "core/pressure_servo.h"

using friction::PistonServo;
using friction::ServoParams;
using friction::ServoState;

namespace {
ServoParams params(double m, double c, double a) {
  ServoParams p;
  p.mass = m;
  p.damping = c;
  p.area = a;
  return p;
}
}  // namespace

TEST(PistonServo, DefaultDampingIsImpedanceOfPressureScale) {
  // zeta A sqrt(rho P): 2 * 3 * sqrt(4 * 25) = 60
  EXPECT_DOUBLE_EQ(friction::default_servo_damping(2.0, 3.0, 4.0, 25.0), 60.0);
}

TEST(PistonServo, ConstantExcessForceRelaxesToTerminalVelocity) {
  // F - P A = F0 constant: v(t) = (F0/C) (1 - exp(-C t / M)), y(t) = integral.
  const double m = 2.0, c = 5.0, area = 3.0, p = 10.0, f0 = 7.0;
  PistonServo s(params(m, c, area), ServoState{});
  const double dt = 1e-3;
  double y = 0.0;
  s.kick(0.0, p * area + f0, p);  // acceleration of the initial state
  const int n = 2000;             // t = 2 = 5 M/C
  for (int k = 0; k < n; ++k) {
    y += s.drift(dt);
    s.kick(dt, p * area + f0, p);
  }
  const double t = n * dt, tau = m / c, vt = f0 / c;
  const double v_exact = vt * (1.0 - std::exp(-t / tau));
  const double y_exact = vt * (t - tau * (1.0 - std::exp(-t / tau)));
  // Second-order scheme: error ~ (dt/tau)^2 relative.
  EXPECT_NEAR(s.velocity(), v_exact, 1e-6 * vt);
  EXPECT_NEAR(y, y_exact, 1e-6 * vt * t);
}

TEST(PistonServo, UndampedPistonOnSpringKeepsPeriodAndAmplitude) {
  // Grains as a linear spring: F = P A + K (y0 - y). Undamped: y = y0 cos(w t).
  const double m = 1.0, k = 400.0, area = 1.0, p = 3.0, y0 = 0.01;
  PistonServo s(params(m, 0.0, area), ServoState{});
  const double w = std::sqrt(k / m), period = 2.0 * M_PI / w;
  const int n_per = 2000;
  const double dt = period / n_per;
  double y = y0;  // displacement from equilibrium
  s.kick(0.0, p * area - k * y, p);
  for (int i = 0; i < 10 * n_per; ++i) {
    y += s.drift(dt);
    s.kick(dt, p * area - k * y, p);
  }
  // After ten periods the piston is back at y0 with zero velocity (Verlet phase
  // error ~ (w dt)^2/24 per radian).
  EXPECT_NEAR(y, y0, 2e-4 * y0);
  EXPECT_NEAR(s.velocity(), 0.0, 2e-3 * w * y0);
}

TEST(PistonServo, DampedPistonOnSpringMatchesClosedForm) {
  const double m = 1.0, k = 100.0, c = 4.0, area = 2.0, p = 1.0, y0 = 1e-3;
  PistonServo s(params(m, c, area), ServoState{});
  const double dt = 1e-4;
  double y = y0;
  s.kick(0.0, p * area - k * y, p);
  const int n = 5000;  // t = 0.5
  for (int i = 0; i < n; ++i) {
    y += s.drift(dt);
    s.kick(dt, p * area - k * y, p);
  }
  const double t = n * dt, g = c / (2 * m), wd = std::sqrt(k / m - g * g);
  const double y_exact = y0 * std::exp(-g * t) * (std::cos(wd * t) + g / wd * std::sin(wd * t));
  EXPECT_NEAR(y, y_exact, 1e-4 * y0);
}

TEST(PistonServo, TimeAveragedForceEqualsTargetInSteadyState) {
  // Grains modelled as a spring with a fluctuating load: F = P A + K (y0 - y) + f(t).
  // Once the transient has decayed, the mean of F over whole periods is P A.
  const double m = 1.0, k = 50.0, c = 3.0, area = 1.5, p = 20.0;
  PistonServo s(params(m, c, area), ServoState{});
  const double dt = 1e-3;
  double y = 0.3, t = 0.0, sum = 0.0;
  auto force = [&](double yy, double tt) { return p * area + k * (0.1 - yy) + 5.0 * std::sin(7.0 * tt); };
  s.kick(0.0, force(y, t), p);
  long count = 0;
  for (int i = 0; i < 200000; ++i) {
    y += s.drift(dt);
    t += dt;
    const double f = force(y, t);
    s.kick(dt, f, p);
    if (t > 20.0) {
      sum += f;
      ++count;
    }
  }
  // Bounded periodic motion: the mean differs from P A only by
  // (M dv + C dy)/(A T) ~ 1e-3 relative at T = 180.
  EXPECT_NEAR(sum / count / area, p, 1e-3 * p);
}

TEST(PistonServo, DashpotStepIsTrapezoidalAndCheckedAgainstDt) {
  // Free piston (drive 0): one step multiplies v by (1 - a) / (1 + a), a = C dt / (2 M)
  for (double a : {0.01, 0.5, 1.0, 3.0}) {
    const double m = 2.0, dt = 1e-3, c = 2.0 * m * a / dt;
    PistonServo s(params(m, c, 1.0), ServoState{1.0, -c / m});  // v = 1, acceleration of the dashpot alone
    s.drift(dt);
    s.kick(dt, 1.0 * 1.0, 1.0);  // F = P A: no drive
    EXPECT_NEAR(s.velocity(), (1 - a) / (1 + a), 1e-12) << a;
    EXPECT_NEAR(servo_damping_step(params(m, c, 1.0), dt), a, 1e-12);
    EXPECT_EQ(servo_check(params(m, c, 1.0), dt, "zeta").empty(), a <= 1.0) << a;
  }
  // the keyword is named, with the way out
  const std::string why = servo_check(params(1e-300, 1.0, 1.0), 1e-6, "mass");
  EXPECT_NE(why.find("keyword 'mass'"), std::string::npos) << why;
  EXPECT_NE(why.find("larger mass"), std::string::npos) << why;
  EXPECT_NE(servo_check(params(1.0, 1e300, 1.0), 1e-6, "zeta").find("smaller zeta"), std::string::npos);
  EXPECT_FALSE(servo_check(params(1.0, INFINITY, 1.0), 1e-6, "zeta").empty());
}
