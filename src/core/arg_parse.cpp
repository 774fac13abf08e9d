#include "arg_parse.h"

#include <cerrno>
#include <cmath>
#include <cstdlib>

#include "arg_error.h"

namespace friction {

double parse_number(const std::string& keyword, const std::string& token) {
  if (token.empty()) throw ArgError(keyword, "expected a number, got an empty string");
  const char* begin = token.c_str();
  char* end = nullptr;
  errno = 0;
  const double v = std::strtod(begin, &end);
  if (end == begin || *end != '\0') throw ArgError(keyword, "expected a number, got '" + token + "'");
  if (errno == ERANGE || !std::isfinite(v))
    throw ArgError(keyword, "number '" + token + "' is not finite or out of range");
  return v;
}

long long parse_integer(const std::string& keyword, const std::string& token) {
  if (token.empty()) throw ArgError(keyword, "expected an integer, got an empty string");
  const char* begin = token.c_str();
  char* end = nullptr;
  errno = 0;
  const long long v = std::strtoll(begin, &end, 10);
  if (end == begin || *end != '\0') throw ArgError(keyword, "expected an integer, got '" + token + "'");
  if (errno == ERANGE) throw ArgError(keyword, "integer '" + token + "' is out of range");
  return v;
}

NumberOrVariable parse_number_or_variable(const std::string& keyword, const std::string& token) {
  NumberOrVariable out;
  if (token.rfind("v_", 0) == 0) {
    if (token.size() == 2) throw ArgError(keyword, "variable reference 'v_' has no name");
    out.is_variable = true;
    out.variable = token.substr(2);
    return out;
  }
  out.value = parse_number(keyword, token);
  return out;
}

const std::string& value_after(const std::vector<std::string>& args, std::size_t i) {
  if (i + 1 >= args.size()) throw ArgError(args[i], "missing value");
  return args[i + 1];
}

void require_positive(double x, const char* name) {
  if (!(x > 0.0) || !std::isfinite(x)) throw ArgError(name, "must be positive, got " + std::to_string(x));
}

}  // namespace friction
