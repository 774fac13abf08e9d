#include "layer_geometry.h"

#include <algorithm>
#include <cmath>

namespace friction {

double sphere_volume_in_slab(double y, double r, double lo, double hi) {
  const double a = std::max(lo, y - r), b = std::min(hi, y + r);
  if (!(b > a)) return 0.0;
  // in u = t - y, relative to the centre (no cancellation of large heights)
  auto primitive = [&](double u) { return r * r * u - u * u * u / 3.0; };
  return M_PI * (primitive(b - y) - primitive(a - y));
}

}  // namespace friction
