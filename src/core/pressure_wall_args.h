// Arguments of `fix ID group pressure/wall ...`, parsed without LIGGGHTS so the
// parser can be unit-tested and fuzzed. Syntax (docs/fix-pressure-wall.md has the full table):
//   bottom G  top G  pressure P|v_name  [vx V|v_name] [shear both|top]
//   [mass M] [zeta Z] [values KEY ...]
// Units follow the LIGGGHTS `units` in force (pressure = force/area,
// velocity = length/time, mass = mass).
#pragma once
#include <optional>
#include <string>
#include <vector>

#include "arg_parse.h"

namespace friction {

enum class ShearMode {
  Both,  // top wall at +vx, bottom wall at -vx (the paper's set-up)
  Top    // top wall at +vx, bottom wall at rest in x
};

struct PressureWallArgs {
  std::string bottom_group;           // fixed in y
  std::string top_group;              // servo-controlled in y
  NumberOrVariable pressure;          // target normal stress on the top wall, > 0
  NumberOrVariable vx;                // wall speed in x (default 0)
  ShearMode shear = ShearMode::Both;
  std::optional<double> mass;         // piston mass; default: mass of the top wall grains
  double zeta = 1.0;                  // damping in units of area*sqrt(rho*P)
  std::vector<std::string> values;    // keyword values: the vector's keys in this order; empty: all
};

// A keyword of the style (a list of keys after `values` ends at one).
bool is_pressure_wall_keyword(const std::string& s);

// Throws ArgError naming the offending keyword. `args` are the tokens after the
// style name.
PressureWallArgs parse_pressure_wall_args(const std::vector<std::string>& args);

}  // namespace friction
