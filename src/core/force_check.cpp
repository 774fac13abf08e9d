#include "force_check.h"

#include <cmath>

namespace friction {

ForceCheck compare_forces(const std::vector<double>& ours, const std::vector<double>& engine,
                          const std::vector<double>& checked, double scale_floor) {
  ForceCheck r;
  r.scale = scale_floor > 0.0 ? scale_floor : 0.0;
  const std::size_t n = checked.size();
  for (std::size_t t = 0; t < n; ++t) {
    if (!(checked[t] > 0.0)) continue;
    ++r.checked;
    const double* e = &engine[3 * t];
    r.scale = std::fmax(r.scale, std::sqrt(e[0] * e[0] + e[1] * e[1] + e[2] * e[2]));
  }
  double worst_abs = -1.0;
  for (std::size_t t = 0; t < n; ++t) {
    if (!(checked[t] > 0.0)) continue;
    const double* o = &ours[3 * t];
    const double* e = &engine[3 * t];
    const double d = std::sqrt((o[0] - e[0]) * (o[0] - e[0]) + (o[1] - e[1]) * (o[1] - e[1]) +
                               (o[2] - e[2]) * (o[2] - e[2]));
    if (!(d <= worst_abs)) {  // NaN counts as worst
      worst_abs = std::isnan(d) ? INFINITY : d;
      r.worst_tag = static_cast<long>(t) + 1;
      for (int k = 0; k < 3; ++k) r.ours[k] = o[k], r.engine[k] = e[k];
    }
  }
  r.worst = r.checked == 0 ? 0.0 : r.scale > 0.0 ? worst_abs / r.scale : (worst_abs > 0.0 ? INFINITY : 0.0);
  return r;
}

}  // namespace friction
