// friction-restitution: restitution coefficient of a binary head-on collision
// under one of LIGGGHTS' normal laws (src/core/restitution.h), and the damping
// that gives a target restitution.
//
//   friction-restitution [--law hertz/stiffness] --kn KN --rho RHO --d D [--d2 D2] --dt DT
//                        (--gamman G | --e E --v-ref V)
//                        [--curve VMIN VMAX N] [--v V]... [--gap G] [--limit-force]
//   friction-restitution --law hooke/stiffness --kn KN ... (as above)
//   friction-restitution --law hertz|hooke --Y Y --nu NU [--vchar VC] ... (--cor C | --e E --v-ref V) ...
//
// si units: KN [Pa] (hertz/stiffness) or [N/m] (hooke/stiffness), Y [Pa] (both
// grains' youngsModulus), NU (poissonsRatio), C (LIGGGHTS' coefficientRestitution,
// the damping parameter of hertz and hooke), VC [m/s] (hooke's
// characteristicVelocity, required there), RHO [kg/m^3], D [m], DT [s],
// velocities [m/s], G [1/(m s)] or [1/s], initial surface gap G [m] (default
// 0: the contact starts in the first step). Prints `gamman G gstar GS`
// (hertz/stiffness, gstar = G d^2 sqrt(rho/kn)), `gamman G` (hooke/stiffness)
// or `coefficientRestitution C` (hertz, hooke), and then a CSV table
// v,v_star,e,contact_time,hertz_time,max_overlap_over_d (v_star = v sqrt(rho/kn),
// or v sqrt(rho/Y*) for hertz and hooke; hooke_time instead of hertz_time for the
// Hooke laws), one row per --v and per point of the log-spaced --curve.
//
// Every input is checked before anything is printed; errors are one line
// `ERROR: friction-restitution: ...` on stderr naming the option as typed,
// exit status 1. The time step is checked against the Hertz collision time
// t_c(v) of every velocity in the terms of the time-step guard
// (src/core/timestep_guard.h): dt > 0.3 t_c(v) is refused (velocity Verlet
// creates energy: e > 1), dt > t_c(v)/10 gets a WARNING on stderr (e accurate
// to 0.01 .. 0.04 only). A computed e > 1.01 (energy created, e.g. by a
// damping too strong for dt) is refused too.
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <set>
#include <string>
#include <vector>

#include "core/arg_error.h"
#include "core/restitution.h"
#include "core/timestep_guard.h"

namespace {

[[noreturn]] void fail(const std::string& msg) {
  std::fprintf(stderr, "ERROR: friction-restitution: %s\n", msg.c_str());
  std::exit(1);
}

std::string num(double x) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.4g", x);
  return buf;
}

double number(int& i, int argc, char** argv) {
  const std::string key = argv[i];
  if (i + 1 >= argc) fail("keyword '" + key + "': missing value");
  char* end = nullptr;
  const double x = std::strtod(argv[++i], &end);
  if (end == argv[i] || *end != '\0' || !std::isfinite(x))
    fail("keyword '" + key + "': expected a finite number, got '" + argv[i] + "'");
  return x;
}

// The option a field of CollisionSetup (the core's ArgError keywords) comes from.
std::string option_of(const std::string& field, bool have_e) {
  static const std::map<std::string, std::string> names = {
      {"d_i", "--d"}, {"d_j", "--d2"},   {"rho", "--rho"}, {"k_n", "--kn"}, {"dt", "--dt"},
      {"v", "--v"},   {"gap", "--gap"},  {"e", "--e"},     {"gamma_n", have_e ? "--e" : "--gamman"},
      {"y_eff", "--Y"}, {"char_vel", "--vchar"}, {"restitution", have_e ? "--e" : "--cor"}};
  const auto it = names.find(field);
  return it == names.end() ? field : it->second;
}

// The law's damping rate gamman / meff [1/time] of the two grains at the
// largest overlap of an elastic collision at speed v (the number whose product
// with dt must stay below ~2 for explicit damping to be stable).
double damping_rate(const friction::CollisionSetup& s, double v) {
  const friction::ContactLaw law = friction::collision_law(s);
  friction::ContactInput in;
  in.radi = 0.5 * s.d_i;
  in.radj = 0.5 * s.d_j;
  in.mi = s.rho * M_PI / 6.0 * s.d_i * s.d_i * s.d_i;
  in.mj = s.rho * M_PI / 6.0 * s.d_j * s.d_j * s.d_j;
  in.delta[0] = in.radi + in.radj - friction::collision_max_overlap(s, v);
  const friction::ContactForcePass c = friction::contact_force_pass(in, law);
  return c.in_contact ? c.gamman * (in.mi + in.mj) / (in.mi * in.mj) : 0.0;
}

// ArgError's what() is "keyword 'field': message"; the message alone.
std::string message_of(const friction::ArgError& err) {
  const std::string prefix = "keyword '" + err.keyword() + "': ";
  const std::string what = err.what();
  return what.compare(0, prefix.size(), prefix) == 0 ? what.substr(prefix.size()) : what;
}

}  // namespace

int main(int argc, char** argv) {
  friction::CollisionSetup s;
  double e_target = 0.0, v_ref = 0.0, youngs = 0.0, poisson = 0.0;
  std::string law_name = "hertz/stiffness";
  std::set<std::string> given;
  struct Velocity {
    double v;
    std::string option;  // how the user gave it: "--v 0.6", "--curve" point, "--v-ref 0.6"
  };
  std::vector<Velocity> velocities;
  for (int i = 1; i < argc; ++i) {
    const std::string key = argv[i];
    if (key != "--v" && key != "--curve" && !given.insert(key).second)
      fail("keyword '" + key + "': given twice");
    if (key == "--kn") s.k_n = number(i, argc, argv);
    else if (key == "--rho") s.rho = number(i, argc, argv);
    else if (key == "--d") s.d_i = number(i, argc, argv);
    else if (key == "--d2") s.d_j = number(i, argc, argv);
    else if (key == "--dt") s.dt = number(i, argc, argv);
    else if (key == "--gap") s.gap = number(i, argc, argv);
    else if (key == "--gamman") s.gamma_n = number(i, argc, argv);
    else if (key == "--Y") youngs = number(i, argc, argv);
    else if (key == "--nu") poisson = number(i, argc, argv);
    else if (key == "--cor") s.restitution = number(i, argc, argv);
    else if (key == "--vchar") s.char_vel = number(i, argc, argv);
    else if (key == "--law") {
      if (i + 1 >= argc) fail("keyword '--law': missing value");
      law_name = argv[++i];
      if (!friction::normal_law_from_name(law_name.c_str(), &s.law) || s.law == friction::NormalLaw::kHookeHysteresis)
        fail("keyword '--law': unknown law '" + law_name + "' (known: hertz/stiffness hertz hooke hooke/stiffness; "
             "hooke/hysteresis's restitution is set by its stiffness ratio, not by damping)");
    }
    else if (key == "--e") e_target = number(i, argc, argv);
    else if (key == "--v-ref") v_ref = number(i, argc, argv);
    else if (key == "--v") {
      const double v = number(i, argc, argv);
      if (!(v > 0.0)) fail("keyword '--v': the impact speed must be > 0, got " + num(v));
      velocities.push_back({v, "--v " + num(v)});
    } else if (key == "--limit-force") s.limit_force = true;
    else if (key == "--curve") {
      const double lo = number(i, argc, argv), hi = number(i, argc, argv);
      const double n = number(i, argc, argv);
      if (!(lo > 0 && hi > lo && n >= 2 && n <= 10000 && n == std::floor(n)))
        fail("keyword '--curve': expected 0 < VMIN < VMAX and an integer N in [2, 10000]");
      for (int k = 0; k < n; ++k) {
        const double v = lo * std::pow(hi / lo, k / (n - 1));
        velocities.push_back({v, "--curve velocity " + num(v)});
      }
    } else fail("unknown keyword '" + key +
               "' (known: --law --kn --Y --nu --vchar --rho --d --d2 --dt --gamman --cor --e --v-ref --v --curve --gap "
               "--limit-force)");
  }

  // ---- presence and ranges, in the user's option names
  const bool stiffness = friction::stiffness_law(s.law);
  const char* damping = stiffness ? "--gamman" : "--cor";
  // the options of the other kind of law
  for (const char* other : stiffness ? std::vector<const char*>{"--Y", "--nu", "--cor", "--vchar"}
                                     : std::vector<const char*>{"--kn", "--gamman"})
    if (given.count(other))
      fail(std::string("keyword '") + other + "': not an option of --law " + law_name +
           (stiffness ? " (--Y --nu --cor --vchar belong to --law hertz and hooke)"
                      : " (--kn --gamman belong to --law hertz/stiffness and hooke/stiffness)"));
  if (s.law != friction::NormalLaw::kHooke && given.count("--vchar"))
    fail("keyword '--vchar': only used with --law hooke (its characteristicVelocity)");
  std::vector<const char*> required = {"--rho", "--d", "--dt"};
  if (stiffness) required.push_back("--kn");
  else required.insert(required.end(), {"--Y", "--nu"});
  if (s.law == friction::NormalLaw::kHooke) required.push_back("--vchar");
  for (const char* req : required)
    if (!given.count(req)) fail(std::string("keyword '") + req + "': missing (required with --law " + law_name + ")");
  const bool have_gamman = given.count(damping) > 0, have_e = given.count("--e") > 0;
  if (have_gamman && have_e) fail(std::string("keywords '") + damping + "' and '--e': give one of them, not both");
  if (!have_gamman && !have_e) fail(std::string("keyword '") + damping + "' or '--e': missing (give one of them)");
  if (stiffness && !(s.k_n > 0.0)) fail("keyword '--kn': must be > 0, got " + num(s.k_n));
  if (!stiffness) {
    if (!(youngs > 0.0)) fail("keyword '--Y': must be > 0, got " + num(youngs));
    if (!(poisson >= 0.0 && poisson <= 0.5)) fail("keyword '--nu': must be in [0, 0.5], got " + num(poisson));
    if (have_gamman && !(s.restitution > 0.0 && s.restitution <= 1.0))
      fail("keyword '--cor': must be in (0, 1], got " + num(s.restitution));
    if (s.law == friction::NormalLaw::kHooke && !(s.char_vel > 0.0))
      fail("keyword '--vchar': must be > 0, got " + num(s.char_vel));
    s.y_eff = friction::effective_youngs_modulus(youngs, poisson, youngs, poisson);
  }
  if (!(s.rho > 0.0)) fail("keyword '--rho': must be > 0, got " + num(s.rho));
  if (!(s.d_i > 0.0)) fail("keyword '--d': must be > 0, got " + num(s.d_i));
  if (given.count("--d2") && !(s.d_j > 0.0)) fail("keyword '--d2': must be > 0, got " + num(s.d_j));
  if (!given.count("--d2")) s.d_j = s.d_i;
  if (!(s.dt > 0.0)) fail("keyword '--dt': must be > 0, got " + num(s.dt));
  if (!(s.gap >= 0.0)) fail("keyword '--gap': must be >= 0, got " + num(s.gap));
  if (stiffness && have_gamman && !(s.gamma_n >= 0.0)) fail("keyword '--gamman': must be >= 0, got " + num(s.gamma_n));
  if (have_e) {
    if (!(e_target > 0.0 && e_target < 1.0)) fail("keyword '--e': the target restitution must be in (0, 1), got " + num(e_target));
    if (!given.count("--v-ref")) fail("keyword '--v-ref': missing (the impact speed at which --e holds)");
    if (!(v_ref > 0.0)) fail("keyword '--v-ref': must be > 0, got " + num(v_ref));
  } else if (given.count("--v-ref")) {
    fail(std::string("keyword '--v-ref': only used with --e (with ") + damping + " there is nothing to fit)");
  }
  if (velocities.empty() && !have_e) fail("keyword '--v' or '--curve': give at least one impact speed");

  // ---- each velocity against the contact law's domain and the time-step guard
  std::vector<Velocity> checked = velocities;
  if (have_e) checked.push_back({v_ref, "--v-ref " + num(v_ref)});
  const double d_min = std::fmin(s.d_i, s.d_j);
  const double root = std::sqrt(s.rho / (stiffness ? s.k_n : s.y_eff));  // v* = v root
  const std::string law_family = friction::collision_time_name(s.law);
  int coarse = 0;
  double worst_ratio = 0.0, worst_v = 0.0, dt_for_worst = 0.0;
  for (const Velocity& c : checked) {
    const double overlap = friction::collision_max_overlap(s, c.v);
    if (!(overlap < 0.5 * d_min))
      fail("keyword '" + c.option.substr(0, c.option.find(' ')) + "': at " + c.option +
           " m/s the grains would overlap by " + num(overlap / d_min) +
           " of the smaller diameter (elastic " + law_family + " estimate; v* = v sqrt(rho/" +
           (stiffness ? "kn" : "Y*") + ") = " + num(c.v * root) +
           "): the contact law needs overlaps << d, i.e. v* << 1");
    const double tc = friction::collision_time(s, c.v);
    const double ratio = s.dt / tc;
    if (ratio > friction::kStabilityDtFraction)
      fail("keyword '--dt': --dt " + num(s.dt) + " s is " + num(ratio) + " t_c at " + c.option +
           " m/s (t_c = " + num(tc) +
           " s, the " + law_family + " collision time at that speed): beyond the stability of velocity Verlet (" +
           num(friction::kStabilityDtFraction) +
           " t_c), the integration creates energy (e > 1); recommended --dt <= t_c/20 = " +
           num(friction::kRecommendedDtFraction * tc) + " s");
    const double steps = (s.gap / c.v + 2.0 * tc) / s.dt;
    if (steps > 0.5 * static_cast<double>(friction::kMaxCollisionSteps)) {
      if (s.gap / c.v > tc)
        fail("keyword '--gap': --gap " + num(s.gap) + " m takes " + num(s.gap / c.v / s.dt) + " steps to close at " +
             c.option + " m/s (limit " + num(0.5 * friction::kMaxCollisionSteps) +
             " steps); use a smaller --gap or a larger --dt");
      fail("keyword '--dt': --dt " + num(s.dt) + " s is t_c/" + num(1.0 / ratio) + " at " + c.option +
           " m/s: the collision would take " + num(steps) + " steps (limit " +
           num(0.5 * friction::kMaxCollisionSteps) + "): too fine; recommended --dt = t_c/20 = " +
           num(friction::kRecommendedDtFraction * tc) + " s");
    }
    if (ratio > friction::kAccuracyDtFraction) {
      ++coarse;
      if (ratio > worst_ratio) {
        worst_ratio = ratio;
        worst_v = c.v;
        dt_for_worst = friction::kRecommendedDtFraction * tc;
      }
    }
  }
  if (coarse > 0)
    std::fprintf(stderr,
                 "WARNING: friction-restitution: --dt %s s is coarser than t_c/10 at %d of the %zu impact speeds "
                 "(t_c/%s at v = %s m/s): e there is accurate to 0.01 .. 0.04 only (time-step guard, "
                 "src/core/timestep_guard.h); recommended --dt <= t_c/20 = %s s at the fastest impact\n",
                 num(s.dt).c_str(), coarse, checked.size(), num(1.0 / worst_ratio).c_str(), num(worst_v).c_str(),
                 num(dt_for_worst).c_str());

  // ---- the collisions; nothing is printed before every one has succeeded
  std::string out;
  char line[512];
  const Velocity* current = nullptr;
  try {
    if (have_e) {
      current = &checked.back();
      s = friction::damping_for_restitution(s, v_ref, e_target);
      const double e_got = friction::head_on_collision(s, v_ref).e;
      if (!(std::fabs(e_got - e_target) <= 1e-6))
        fail("keyword '--e': no damping found that gives e = " + num(e_target) + " at --v-ref " + num(v_ref) +
             " with this --dt (got " + num(e_got) + ")");
    }
    const double dred = s.d_i * s.d_j / (s.d_i + s.d_j) * 2.0;
    if (s.law == friction::NormalLaw::kHertzStiffness)
      std::snprintf(line, sizeof line, "gamman %.10g gstar %.10g\n", s.gamma_n, s.gamma_n * dred * dred * root);
    else if (stiffness)
      std::snprintf(line, sizeof line, "gamman %.10g\n", s.gamma_n);
    else
      std::snprintf(line, sizeof line, "coefficientRestitution %.10g\n", s.restitution);
    out += line;
    out += law_family == "Hertz" ? "v,v_star,e,contact_time,hertz_time,max_overlap_over_d\n"
                                 : "v,v_star,e,contact_time,hooke_time,max_overlap_over_d\n";
    const std::string damping_given =
        have_e ? "--e " + num(e_target) : stiffness ? "--gamman " + num(s.gamma_n) : "--cor " + num(s.restitution);
    for (const Velocity& c : velocities) {
      current = &c;
      const friction::CollisionResult r = friction::head_on_collision(s, c.v);
      if (!(r.e <= 1.01))
        fail("at " + c.option + " m/s the integration created energy (e = " + num(r.e) +
             " > 1): --dt " + num(s.dt) + " s is too coarse for the damping (" +
             damping_given + "; dt gamman / meff = " + num(s.dt * damping_rate(s, c.v)) +
             " at the largest overlap, explicit damping is unstable above ~2); use a smaller --dt");
      std::snprintf(line, sizeof line, "%.8g,%.8g,%.10f,%.8g,%.8g,%.6g\n", c.v, c.v * root, r.e, r.contact_time,
                    friction::collision_time(s, c.v), r.max_overlap / dred);
      out += line;
    }
  } catch (const friction::ArgError& err) {
    const std::string where = current ? " (at " + current->option + " m/s)" : "";
    if (err.keyword() == "dt")  // the step budget is checked above: what is left is a capture by the damping
      fail("the grains did not separate within " + num(friction::kMaxCollisionSteps) + " steps" + where +
           ": captured by the damping (" +
           (have_e ? "--e " + num(e_target) : stiffness ? "--gamman " + num(s.gamma_n) : "--cor " + num(s.restitution)) +
           "); use a weaker damping or --limit-force");
    fail("keyword '" + option_of(err.keyword(), have_e) + "': " + message_of(err) + where);
  }
  std::fputs(out.c_str(), stdout);
  return 0;
}
