// libFuzzer target over the argument parsers of src/core (the code every
// LIGGGHTS `fix pressure/wall` / `compute dissipation` line goes through) and
// the restitution setup checks. The input bytes are split at NUL/space into
// tokens; the first byte chooses the parser. Any outcome other than a parsed
// result or friction::ArgError (a crash, another exception, a sanitizer
// report, a hang) is a failure. Built with -DFRICTION_FUZZ=ON (clang).
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "core/arg_error.h"
#include "core/dissipation_args.h"
#include "core/pressure_wall_args.h"
#include "core/restitution.h"

namespace {

std::vector<std::string> tokens(const uint8_t* data, size_t size) {
  std::vector<std::string> out;
  std::string cur;
  for (size_t i = 0; i < size; ++i) {
    const char c = static_cast<char>(data[i]);
    if (c == '\0' || c == ' ') {
      if (!cur.empty()) out.push_back(cur);
      cur.clear();
    } else {
      cur.push_back(c);
    }
  }
  if (!cur.empty()) out.push_back(cur);
  return out;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size == 0) return 0;
  const std::vector<std::string> args = tokens(data + 1, size - 1);
  try {
    switch (data[0] % 3) {
      case 0:
        (void)friction::parse_pressure_wall_args(args);
        break;
      case 1:
        (void)friction::parse_dissipation_args(args);
        break;
      default: {
        // numbers for the collision setup: each token through the same number parser
        friction::CollisionSetup s;
        double* fields[] = {&s.d_i, &s.d_j, &s.rho, &s.k_n, &s.gamma_n, &s.dt, &s.gap};
        double v = 1.0;
        for (size_t k = 0; k < args.size() && k < 8; ++k) {
          const double x = friction::parse_number("fuzz", args[k]);
          if (k < 7) *fields[k] = x; else v = x;
        }
        // bound the work of one input: the integrator's step count is ~ t_c / dt
        if (s.dt > 0 && s.d_i > 0 && s.d_j > 0 && s.rho > 0 && s.k_n > 0 && v > 0 &&
            friction::collision_time(s, v) / s.dt < 1e4 && s.gap / (v * s.dt) < 1e4)
          (void)friction::head_on_collision(s, v);
        break;
      }
    }
  } catch (const friction::ArgError&) {
    // the documented outcome of bad input
  }
  return 0;
}
