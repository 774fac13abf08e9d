// The one way both styles (and the sampler) stop a run: an `ERROR:` line that
// starts with the style's name, so every message names the style and, where
// it applies, the keyword. LIGGGHTS' Error::all aborts the process (no
// exceptions): validation that must be unit-tested lives in src/core and
// throws friction::ArgError, which the styles turn into this call.
#pragma once

#include <string>

#include "error.h"

namespace friction {

[[noreturn]] inline void style_error(LAMMPS_NS::Error* error, const char* style, const std::string& msg) {
  // Static: error->all prints it and exits from inside this frame (LIGGGHTS)
  // or throws (LAMMPS built with exceptions); either way the text must stay
  // valid while the engine prints it. (The second, garbled line that
  // LIGGGHTS 3.8 sometimes prints after an ERROR is its own "Tip of the
  // day", from a freed temporary: also after its stock styles' errors.)
  static std::string message;
  message = std::string(style) + ": " + msg;
  error->all(FLERR, message.c_str());
  throw;  // not reached: error->all aborts
}

// A WARNING line with the style's name (printed once, by rank 0).
inline void style_warning(LAMMPS_NS::Error* error, const char* style, const std::string& msg) {
  const std::string message = std::string(style) + ": " + msg;
  error->warning(FLERR, message.c_str());
}

}  // namespace friction
