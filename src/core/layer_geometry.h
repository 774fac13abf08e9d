// Geometry of the sheared layer, engine-independent: where the layer ends at
// each wall, the inner slab over which the stress is averaged, the bins of a
// profile across the gap, and the fraction of a contact's branch vector that
// lies in a y interval. Lengths in any consistent unit; y is the gradient
// direction (bottom wall at low y).
#pragma once

#include <cmath>

namespace friction {

inline constexpr double kPi = 3.14159265358979323846;

// 4/3 pi r^3 with pow(r, 3), which fix pressure/wall has always used for its
// mean density (the servo's dashpot): r * r * r differs in the last bit for
// many radii, and with it the wall motion of a run.
inline double sphere_volume(double radius) { return 4.0 / 3.0 * kPi * std::pow(radius, 3); }

// d such that N (4/3) pi d^3 / 8 = V_s (the paper's definition; the
// volume-equivalent mean diameter of a polydisperse group). 0 unless both > 0.
double mean_diameter(double solid_volume, double n_grains);

// Fraction of the y extent of the segment between ya and yb that lies in
// [lo, hi]. A segment of no y extent (ya == yb, a horizontal branch vector)
// counts wholly where it lies: 1 if lo <= ya <= hi, else 0.
inline double branch_fraction(double ya, double yb, double lo, double hi) {
  const double a = ya < yb ? ya : yb, b = ya < yb ? yb : ya;
  if (b > a) {
    const double top = b < hi ? b : hi, bottom = a > lo ? a : lo;
    return top > bottom ? (top - bottom) / (b - a) : 0.0;
  }
  return (a >= lo && a <= hi) ? 1.0 : 0.0;
}

struct Interval {
  double lo = 0.0, hi = 0.0;
  double length() const { return hi - lo; }
};

// The slab over which Eq. 7 averages the contact stress between walls: the
// layer without one grain diameter d at each wall (the wall grains are driven,
// not free, so a volume that contains them does not average the stress of the
// flowing grains). The whole layer when there are no walls or h <= 3 d.
Interval inner_slab(const Interval& layer, double d, bool walls);

// Where the layer ends at one wall in a sample, and the wall's x velocity.
// `contacts`: sums over the contacts of the group's grains with this wall's
// grains (each contact once) of the wall grain's y and v_x. `grains`: sums
// over all of this wall's grains. The bound is the mean height of the touching
// wall grains, the speed theirs; a wall touched by no grain in this sample (a
// dilute gas at the wall) moves rigidly, so its bound is its grains' mean
// height plus the offset of the touching grains last seen (`offset`, updated
// when there are contacts; 0 before any) and its speed its grains' mean.
struct WallSums {
  double count = 0.0, y_sum = 0.0, vx_sum = 0.0;
};
struct WallBound {
  double y = 0.0, vx = 0.0;
  bool touched = false;
};
WallBound wall_bound(const WallSums& contacts, const WallSums& grains, double& offset);

// Bins of equal height across [lo, hi]; index() clamps to the end bins.
struct BinGrid {
  double lo = 0.0, hi = 0.0;
  int n = 1;
  double width() const { return (hi - lo) / n; }
  int index(double y) const {
    const double w = width();
    if (!(w > 0.0)) return 0;
    const double k = std::floor((y - lo) / w);
    if (!(k >= 0.0)) return 0;  // below, or NaN
    return k >= n ? n - 1 : static_cast<int>(k);
  }
  double centre(int b) const { return lo + (b + 0.5) * width(); }
};

// BinGrid::index with the bin height's inverse kept (one multiplication per call).
struct BinIndex {
  double lo, inv_width;
  int n;
  explicit BinIndex(const BinGrid& g) : lo(g.lo), inv_width(g.width() > 0.0 ? 1.0 / g.width() : 0.0), n(g.n) {}
  int operator()(double y) const {
    const double k = std::floor((y - lo) * inv_width);
    if (!(k >= 0.0)) return 0;  // below, or NaN
    return k >= n ? n - 1 : static_cast<int>(k);
  }
};

// Number of bins of the profile that the kinetic stress subtracts: bins about
// one mean diameter high, at least one.
int bins_of_diameter(double height, double d);

// Calls f(bin, fraction) for every bin that the y extent of the segment
// [ya, yb] overlaps, with branch_fraction's fraction of that bin (a segment of
// no y extent: its bin, fraction 1, if it lies in [lo, hi]).
template <class F>
void for_each_bin_fraction(const BinGrid& g, double ya, double yb, F&& f) {
  const double a = ya < yb ? ya : yb, b = ya < yb ? yb : ya;
  if (!(b > a)) {
    if (a >= g.lo && a <= g.hi) f(g.index(a), 1.0);
    return;
  }
  if (b <= g.lo || a >= g.hi) return;
  const int first = g.index(a), last = g.index(b);
  const double w = g.width();
  for (int k = first; k <= last; ++k) {
    const double bin_lo = g.lo + k * w, bin_hi = k == g.n - 1 ? g.hi : g.lo + (k + 1) * w;
    const double lo = a > bin_lo ? a : bin_lo, hi = b < bin_hi ? b : bin_hi;
    if (hi > lo) f(k, (hi - lo) / (b - a));
  }
}

}  // namespace friction
