#include "pressure_wall_outputs.h"

namespace friction {

void WallForceSums::to_array(double* out) const {
  for (int k = 0; k < 3; ++k) {
    out[k] = top_force[k];
    out[3 + k] = bottom_force[k];
  }
  out[6] = top_y;
  out[7] = bottom_y;
  out[8] = escaped;
}

WallForceSums WallForceSums::from_array(const double* in) {
  return {{in[0], in[1], in[2]}, {in[3], in[4], in[5]}, in[6], in[7], in[8]};
}

double wall_power(const WallForceSums& s, const WallMotion& m) {
  return -(s.top_force[0] * m.vx_top + s.top_force[1] * m.vy + s.bottom_force[0] * m.vx_bottom);
}

void TrapezoidWork::add(double power, double dt, bool accumulate) {
  if (accumulate && have_power) work += 0.5 * dt * (power + last_power);
  last_power = power;
  have_power = true;
}

void pressure_wall_columns(const WallForceSums& s, double top_count, double bottom_count, const WallMotion& m,
                           double area, double pressure, const TrapezoidWork& w, double out[wall::kNumColumns],
                           double* top_centroid, double* bottom_centroid) {
  using namespace wall;
  *top_centroid = s.top_y / top_count;
  *bottom_centroid = s.bottom_y / bottom_count;
  const double gap = *top_centroid - *bottom_centroid;
  out[kSigmaTop] = s.top_force[1] / area;
  out[kTarget] = pressure;
  out[kSigmaBottom] = -s.bottom_force[1] / area;
  out[kShear] = (s.bottom_force[0] - s.top_force[0]) / (2.0 * area);
  out[kGap] = gap;
  out[kVy] = m.vy;
  out[kPower] = wall_power(s, m);
  out[kWork] = w.work;
  out[kVxTop] = m.vx_top;
  out[kShearRate] = (m.vx_top - m.vx_bottom) / gap;
  out[kShearTop] = -s.top_force[0] / area;
  out[kShearBottom] = s.bottom_force[0] / area;
  out[kPowerShear] = -(s.top_force[0] * m.vx_top + s.bottom_force[0] * m.vx_bottom);
  out[kPowerPiston] = -s.top_force[1] * m.vy;
}

}  // namespace friction
