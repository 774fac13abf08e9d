// Errors raised by the engine-independent parsers and laws in src/core.
// The LIGGGHTS adapters catch them and turn them into `ERROR:` lines that name
// the style and keyword; unit tests catch them directly.
#pragma once
#include <stdexcept>
#include <string>

namespace friction {

class ArgError : public std::runtime_error {
 public:
  ArgError(std::string keyword, const std::string& message)
      : std::runtime_error("keyword '" + keyword + "': " + message), keyword_(std::move(keyword)) {}
  const std::string& keyword() const { return keyword_; }

 private:
  std::string keyword_;
};

}  // namespace friction
