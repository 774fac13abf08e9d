// friction-restitution: restitution coefficient of a binary head-on collision
// under the paper's contact law (src/core/restitution.h), and the damping
// that gives a target restitution.
//
//   friction-restitution --kn KN --rho RHO --d D [--d2 D2] --dt DT
//                        (--gamman G | --e E --v-ref V)
//                        [--curve VMIN VMAX N] [--v V]... [--gap G] [--limit-force]
//
// si units: KN [Pa], RHO [kg/m^3], D [m], DT [s], velocities [m/s], G [1/(m s)],
// initial surface gap G [m] (default 0: the contact starts in the first step).
// Prints `gamman G gstar GS` (gstar = G d^2 sqrt(rho/kn)) and then a CSV
// table v,v_star,e,contact_time,hertz_time,max_overlap_over_d (v_star = v sqrt(rho/kn)),
// one row per --v and per point of the log-spaced --curve.
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "core/arg_error.h"
#include "core/restitution.h"

namespace {

[[noreturn]] void fail(const std::string& msg) {
  std::fprintf(stderr, "ERROR: friction-restitution: %s\n", msg.c_str());
  std::exit(1);
}

double number(int& i, int argc, char** argv) {
  const std::string key = argv[i];
  if (i + 1 >= argc) fail("keyword '" + key + "': missing value");
  char* end = nullptr;
  const double x = std::strtod(argv[++i], &end);
  if (end == argv[i] || *end != '\0' || !std::isfinite(x))
    fail("keyword '" + key + "': expected a number, got '" + argv[i] + "'");
  return x;
}

}  // namespace

int main(int argc, char** argv) {
  friction::CollisionSetup s;
  double e_target = -1.0, v_ref = -1.0;
  bool have_gamman = false;
  std::vector<double> velocities;
  for (int i = 1; i < argc; ++i) {
    const std::string key = argv[i];
    if (key == "--kn") s.k_n = number(i, argc, argv);
    else if (key == "--rho") s.rho = number(i, argc, argv);
    else if (key == "--d") s.d_i = number(i, argc, argv);
    else if (key == "--d2") s.d_j = number(i, argc, argv);
    else if (key == "--dt") s.dt = number(i, argc, argv);
    else if (key == "--gap") s.gap = number(i, argc, argv);
    else if (key == "--gamman") { s.gamma_n = number(i, argc, argv); have_gamman = true; }
    else if (key == "--e") e_target = number(i, argc, argv);
    else if (key == "--v-ref") v_ref = number(i, argc, argv);
    else if (key == "--v") velocities.push_back(number(i, argc, argv));
    else if (key == "--limit-force") s.limit_force = true;
    else if (key == "--curve") {
      const double lo = number(i, argc, argv), hi = number(i, argc, argv);
      const double n = number(i, argc, argv);
      if (!(lo > 0 && hi > lo && n >= 2 && n <= 10000 && n == std::floor(n)))
        fail("keyword '--curve': expected 0 < VMIN < VMAX and an integer N in [2, 10000]");
      for (int k = 0; k < n; ++k) velocities.push_back(lo * std::pow(hi / lo, k / (n - 1)));
    } else fail("unknown keyword '" + key + "'");
  }
  if (s.d_j == 0.0) s.d_j = s.d_i;
  if (have_gamman == (e_target >= 0.0)) fail("keyword '--gamman' or '--e': give exactly one of them");
  try {
    if (!have_gamman) {
      if (!(v_ref > 0.0)) fail("keyword '--v-ref': a positive reference velocity is needed with --e");
      s.gamma_n = friction::gamma_n_for_restitution(s, v_ref, e_target);
    }
    const double dred = s.d_i * s.d_j / (s.d_i + s.d_j) * 2.0;
    std::printf("gamman %.10g gstar %.10g\n", s.gamma_n, s.gamma_n * dred * dred * std::sqrt(s.rho / s.k_n));
    std::printf("v,v_star,e,contact_time,hertz_time,max_overlap_over_d\n");
    for (double v : velocities) {
      const friction::CollisionResult c = friction::head_on_collision(s, v);
      std::printf("%.8g,%.8g,%.10f,%.8g,%.8g,%.6g\n", v, v * std::sqrt(s.rho / s.k_n), c.e, c.contact_time,
                  friction::hertz_contact_time(s, v), c.max_overlap / dred);
    }
  } catch (const friction::ArgError& err) {
    fail(std::string("keyword '--") + err.keyword() + "': " + err.what());
  }
  return 0;
}
