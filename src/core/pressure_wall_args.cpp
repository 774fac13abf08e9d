#include "pressure_wall_args.h"

#include <algorithm>

#include "arg_error.h"
#include "output_layout.h"

namespace friction {

bool is_pressure_wall_keyword(const std::string& s) {
  static const char* const kKeywords[] = {"bottom", "top", "pressure", "vx", "shear", "mass", "zeta", "values"};
  return std::find(std::begin(kKeywords), std::end(kKeywords), s) != std::end(kKeywords);
}

PressureWallArgs parse_pressure_wall_args(const std::vector<std::string>& args) {
  PressureWallArgs out;
  bool have_pressure = false;
  for (std::size_t i = 0; i < args.size();) {
    const std::string& key = args[i];
    std::size_t used = 2;
    if (key == "bottom") {
      out.bottom_group = value_after(args, i);
    } else if (key == "top") {
      out.top_group = value_after(args, i);
    } else if (key == "pressure") {
      out.pressure = parse_number_or_variable(key, value_after(args, i));
      if (!out.pressure.is_variable && !(out.pressure.value > 0.0))
        throw ArgError(key, "must be > 0, got " + value_after(args, i));
      have_pressure = true;
    } else if (key == "vx") {
      out.vx = parse_number_or_variable(key, value_after(args, i));
    } else if (key == "shear") {
      const std::string& v = value_after(args, i);
      if (v == "both")
        out.shear = ShearMode::Both;
      else if (v == "top")
        out.shear = ShearMode::Top;
      else
        throw ArgError(key, "expected 'both' or 'top', got '" + v + "'");
    } else if (key == "mass") {
      const double m = parse_number(key, value_after(args, i));
      if (!(m > 0.0)) throw ArgError(key, "must be > 0, got " + value_after(args, i));
      out.mass = m;
    } else if (key == "zeta") {
      const double z = parse_number(key, value_after(args, i));
      if (!(z >= 0.0)) throw ArgError(key, "must be >= 0, got " + value_after(args, i));
      out.zeta = z;
    } else if (key == "values") {
      if (!out.values.empty()) throw ArgError(key, "given twice");
      out.values = pressure_wall_layout().keys_after(args, i, is_pressure_wall_keyword);
      used = 1 + out.values.size();
    } else {
      throw ArgError(key, "unknown keyword");
    }
    i += used;
  }
  if (out.bottom_group.empty()) throw ArgError("bottom", "required keyword is missing");
  if (out.top_group.empty()) throw ArgError("top", "required keyword is missing");
  if (out.bottom_group == out.top_group)
    throw ArgError("top", "top and bottom walls must be different groups");
  if (!have_pressure) throw ArgError("pressure", "required keyword is missing");
  return out;
}

}  // namespace friction
