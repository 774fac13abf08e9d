#include "layer_geometry.h"

#include <algorithm>
#include <cmath>

namespace friction {

double mean_diameter(double solid_volume, double n_grains) {
  if (!(solid_volume > 0.0) || !(n_grains > 0.0)) return 0.0;
  return std::cbrt(6.0 * solid_volume / (kPi * n_grains));
}

Interval inner_slab(const Interval& layer, double d, bool walls) {
  if (walls && layer.length() > 3.0 * d) return {layer.lo + d, layer.hi - d};
  return layer;
}

WallBound wall_bound(const WallSums& contacts, const WallSums& grains, double& offset) {
  WallBound w;
  const double mean = grains.count > 0.0 ? grains.y_sum / grains.count : 0.0;
  if (contacts.count > 0.0) {
    w.y = contacts.y_sum / contacts.count;
    w.vx = contacts.vx_sum / contacts.count;
    w.touched = true;
    offset = w.y - mean;
  } else {
    w.y = mean + offset;
    w.vx = grains.count > 0.0 ? grains.vx_sum / grains.count : 0.0;
  }
  return w;
}

int bins_of_diameter(double height, double d) {
  if (!(height > 0.0) || !(d > 0.0)) return 1;
  const double n = std::floor(height / d + 0.5);
  return n < 1.0 ? 1 : n > 1e6 ? 1000000 : static_cast<int>(n);
}

}  // namespace friction
