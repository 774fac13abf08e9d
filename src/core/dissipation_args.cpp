#include "dissipation_args.h"

#include "arg_error.h"
#include "arg_parse.h"

namespace friction {

namespace {
bool parse_on_off(const std::string& key, const std::string& v) {
  if (v == "on" || v == "yes") return true;
  if (v == "off" || v == "no") return false;
  throw ArgError(key, "expected 'on' or 'off', got '" + v + "'");
}
}  // namespace

DissipationArgs parse_dissipation_args(const std::vector<std::string>& args) {
  DissipationArgs out;
  for (std::size_t i = 0; i < args.size(); i += 2) {
    const std::string& key = args[i];
    if (key == "wall") {
      out.wall_fix = value_after(args, i);
    } else if (key == "start") {
      out.start = parse_integer(key, value_after(args, i));
      if (out.start < 0) throw ArgError(key, "must be >= 0, got " + value_after(args, i));
    } else if (key == "every") {
      out.every = parse_integer(key, value_after(args, i));
      if (out.every < 1) throw ArgError(key, "must be >= 1, got " + value_after(args, i));
    } else if (key == "tangential_damping") {
      out.tangential_damping = parse_on_off(key, value_after(args, i));
    } else if (key == "limitForce") {
      out.limit_force = parse_on_off(key, value_after(args, i));
    } else if (key == "profile") {
      const long long n = parse_integer(key, value_after(args, i));
      if (n < 1 || n > kMaxProfileBins)
        throw ArgError(key, "the number of bins must be in 1.." + std::to_string(kMaxProfileBins) + ", got " +
                                value_after(args, i));
      out.profile_bins = static_cast<int>(n);
    } else {
      throw ArgError(key, "unknown keyword");
    }
  }
  return out;
}

}  // namespace friction
