#include "dissipation_args.h"

#include <algorithm>

#include "arg_error.h"
#include "arg_parse.h"
#include "output_layout.h"

namespace friction {

namespace {
bool parse_on_off(const std::string& key, const std::string& v) {
  if (v == "on" || v == "yes") return true;
  if (v == "off" || v == "no") return false;
  throw ArgError(key, "expected 'on' or 'off' (or 'yes', 'no'), got '" + v + "'");
}

// The keywords of the style: a list of keys (values, profile_values) ends at the next one.
const char* const kKeywords[] = {"wall", "wall_groups", "layer", "start", "every", "tangential_damping",
                                 "limitForce", "limit_damping", "profile", "impact_velocity", "values",
                                 "profile_values", "timestep_check", "check_forces", "ledger"};
}  // namespace

bool is_dissipation_keyword(const std::string& s) {
  return std::find(std::begin(kKeywords), std::end(kKeywords), s) != std::end(kKeywords);
}

namespace {
// the n-th value after keyword args[i] (n = 1, 2)
const std::string& nth_value(const std::vector<std::string>& args, std::size_t i, std::size_t n) {
  if (i + n >= args.size())
    throw ArgError(args[i], n == 1 ? "missing value" : "expects " + std::to_string(n) + " values");
  return args[i + n];
}
}  // namespace

DissipationArgs parse_dissipation_args(const std::vector<std::string>& args, DissipationEngine engine) {
  const bool lammps = engine == DissipationEngine::kLammps;
  const std::string limit_keyword = lammps ? "limit_damping" : "limitForce";
  DissipationArgs out;
  std::string layer_keyword;  // the keyword that set the layer, for conflicts
  auto set_layer = [&](const std::string& key) {
    if (!layer_keyword.empty() && layer_keyword != key)
      throw ArgError(key, "cannot be combined with '" + layer_keyword +
                              "': the layer comes from one of wall, wall_groups, layer");
    layer_keyword = key;
  };
  for (std::size_t i = 0; i < args.size();) {
    const std::string& key = args[i];
    std::size_t used = 2;
    if (key == "wall") {
      set_layer(key);
      out.wall_fix = value_after(args, i);
    } else if (key == "wall_groups") {
      set_layer(key);
      out.wall_bottom = nth_value(args, i, 1);
      out.wall_top = nth_value(args, i, 2);
      if (out.wall_bottom == out.wall_top) throw ArgError(key, "the bottom and top groups must differ");
      used = 3;
    } else if (key == "layer") {
      set_layer(key);
      out.layer_lo = parse_number(key, nth_value(args, i, 1));
      out.layer_hi = parse_number(key, nth_value(args, i, 2));
      if (!(out.layer_hi > out.layer_lo))
        throw ArgError(key, "YHI must be above YLO, got " + args[i + 1] + " " + args[i + 2]);
      out.fixed_layer = true;
      used = 3;
    } else if (key == "start") {
      out.start = parse_integer(key, value_after(args, i));
      if (out.start < 0) throw ArgError(key, "must be >= 0, got " + value_after(args, i));
    } else if (key == "every") {
      out.every = parse_integer(key, value_after(args, i));
      if (out.every < 1) throw ArgError(key, "must be >= 1, got " + value_after(args, i));
    } else if (key == "tangential_damping") {
      out.tangential_damping = parse_on_off(key, value_after(args, i));
      out.tangential_damping_given = true;
    } else if (key == limit_keyword) {
      out.limit_force = parse_on_off(key, value_after(args, i));
      out.limit_force_given = true;
    } else if (key == "limitForce" || key == "limit_damping") {
      throw ArgError(key, std::string("is the option's name on ") + (lammps ? "LIGGGHTS" : "LAMMPS") + "; on " +
                              (lammps ? "LAMMPS (pair_style gran/hertz/history ... limit_damping)" : "LIGGGHTS") +
                              " the keyword is '" + limit_keyword + "'");
    } else if (key == "profile") {
      const long long n = parse_integer(key, value_after(args, i));
      if (n < 1 || n > kMaxProfileBins)
        throw ArgError(key, "the number of bins must be in 1.." + std::to_string(kMaxProfileBins) + ", got " +
                                value_after(args, i));
      out.profile_bins = static_cast<int>(n);
    } else if (key == "impact_velocity") {
      out.impact_velocity = parse_number(key, value_after(args, i));
      if (!(out.impact_velocity > 0.0)) throw ArgError(key, "must be > 0, got " + value_after(args, i));
    } else if (key == "values" || key == "profile_values") {
      const bool vec = key == "values";
      std::vector<std::string>& list = vec ? out.values : out.profile_values;
      if (!list.empty()) throw ArgError(key, "given twice");
      list = (vec ? diss::vector_layout().layout : profile_layout()).keys_after(args, i, is_dissipation_keyword);
      used = 1 + list.size();
    } else if (key == "check_forces") {
      out.check_forces = parse_on_off(key, value_after(args, i));
    } else if (key == "ledger") {
      out.ledger = parse_on_off(key, value_after(args, i));
      if (out.ledger && lammps)
        throw ArgError(key, "the energy ledger is booked by the package's LIGGGHTS contact models; not available on LAMMPS");
    } else if (key == "timestep_check") {
      const std::string& v = value_after(args, i);
      if (v != "warn" && v != "error") throw ArgError(key, "expected 'warn' or 'error', got '" + v + "'");
      out.timestep_error = v == "error";
    } else {
      throw ArgError(key, "unknown keyword");
    }
    i += used;
  }
  if (!out.profile_values.empty() && out.profile_bins == 0)
    throw ArgError("profile_values", "needs keyword profile N (the number of bins)");
  return out;
}

}  // namespace friction
