// Small 3-vector helpers of the contact kernels (hertz_history_contact.cpp,
// contact_power.cpp). The order of the operations is fixed: the kernels
// reproduce LIGGGHTS' arithmetic, which sums the components in x, y, z order.
#pragma once

namespace friction {

inline double dot3(const double a[3], const double b[3]) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }

// out = a x b (out must not alias a or b)
inline void cross3(const double a[3], const double b[3], double out[3]) {
  out[0] = a[1] * b[2] - a[2] * b[1];
  out[1] = a[2] * b[0] - a[0] * b[2];
  out[2] = a[0] * b[1] - a[1] * b[0];
}

}  // namespace friction
