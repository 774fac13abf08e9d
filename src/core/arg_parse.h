// Strict token parsing shared by the style argument parsers.
// A number must be the whole token ("1e3" yes, "1e3x" or "" no); a value may
// instead name an equal-style variable as "v_name" (LAMMPS convention).
#pragma once
#include <string>
#include <vector>

namespace friction {

// A style argument that is either a constant or the name of an equal-style
// variable, evaluated by the engine adapter.
struct NumberOrVariable {
  bool is_variable = false;
  double value = 0.0;    // valid when !is_variable
  std::string variable;  // name without the "v_" prefix when is_variable
};

// Throws ArgError(keyword, ...) unless `token` is a complete finite number.
double parse_number(const std::string& keyword, const std::string& token);
// Throws ArgError unless `token` is a complete integer.
long long parse_integer(const std::string& keyword, const std::string& token);
// "v_name" -> variable, otherwise a number as parse_number.
NumberOrVariable parse_number_or_variable(const std::string& keyword, const std::string& token);
// The value following keyword args[i]; throws ArgError(keyword, "missing value")
// when the argument list ends.
const std::string& value_after(const std::vector<std::string>& args, std::size_t i);
// Throws ArgError(name, "must be positive, got x") unless x is finite and > 0.
void require_positive(double x, const char* name);

}  // namespace friction
