#include "kinetic_stress.h"

namespace friction {

void MomentumSums::to_array(double* out) const {
  out[0] = m;
  for (int a = 0; a < 3; ++a) out[1 + a] = p[a];
  for (int k = 0; k < kNumSym; ++k) out[4 + k] = s[k];
}

MomentumSums MomentumSums::from_array(const double* in) {
  MomentumSums r;
  r.m = in[0];
  for (int a = 0; a < 3; ++a) r.p[a] = in[1 + a];
  for (int k = 0; k < kNumSym; ++k) r.s[k] = in[4 + k];
  return r;
}

void fluctuation_sums(const MomentumSums& part, const MomentumSums& bin, double out[kNumSym]) {
  for (int k = 0; k < kNumSym; ++k) out[k] = 0.0;
  if (!(bin.m > 0.0) || !(part.m > 0.0)) return;
  const double u[3] = {bin.p[0] / bin.m, bin.p[1] / bin.m, bin.p[2] / bin.m};
  static constexpr int ia[kNumSym] = {0, 1, 2, 0, 0, 1}, ib[kNumSym] = {0, 1, 2, 1, 2, 2};
  for (int k = 0; k < kNumSym; ++k) {
    const int a = ia[k], b = ib[k];
    out[k] = part.s[k] - u[a] * part.p[b] - part.p[a] * u[b] + part.m * u[a] * u[b];
  }
}

void symmetric_tensor(const double sym[kNumSym], double volume, double out[3][3]) {
  const double f = volume > 0.0 ? 1.0 / volume : 0.0;
  out[0][0] = sym[kXX] * f;
  out[1][1] = sym[kYY] * f;
  out[2][2] = sym[kZZ] * f;
  out[0][1] = out[1][0] = sym[kXY] * f;
  out[0][2] = out[2][0] = sym[kXZ] * f;
  out[1][2] = out[2][1] = sym[kYZ] * f;
}

}  // namespace friction
