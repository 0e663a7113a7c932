#pragma once
/// \file
/// Where the example program finds its data: the built-in scenarios, the shipped policies and the
/// plotting tools. One place, so that how the program locates them is decided here only.

#include <cstdlib>
#include <string>

namespace rogue::examples {

/// The directory of the built-in scenarios (ROGUE_SCENARIO_DIR in the environment overrides it).
inline std::string scenario_dir() {
  if (const char* env = std::getenv("ROGUE_SCENARIO_DIR")) return env;
  return ROGUE_SCENARIO_DIR;
}

/// The directory of the shipped policies (ROGUE_CONTROLLER_DIR in the environment overrides it).
inline std::string controller_dir() {
  if (const char* env = std::getenv("ROGUE_CONTROLLER_DIR")) return env;
  return ROGUE_CONTROLLER_DIR;
}

/// The directory of the plotting tools (plot_*.py, python.sh).
inline std::string tools_dir() {
  return ROGUE_TOOLS_DIR;
}

}  // namespace rogue::examples
