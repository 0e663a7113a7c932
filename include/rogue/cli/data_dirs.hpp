#pragma once
/// \file
/// Where the program finds its data: the built-in scenarios, the shipped policies and the
/// plotting tools. One place, so that how the program locates them is decided here only.
///
/// Each directory is looked up in this order (the first that applies wins):
///  1. `$ROGUE_SCENARIO_DIR` or `$ROGUE_CONTROLLER_DIR`: that one directory (kept for older
///     scripts);
///  2. `$ROGUE_DATA_DIR/scenarios`, `/controllers`, `/tools`: the one documented variable, for a
///     data directory moved away from the program;
///  3. `<dir of the executable>/../share/rogue/...`: the installed layout (`cmake --install`, the
///     .deb), found through /proc/self/exe, so a copied or moved prefix still works;
///  4. the source tree's directories compiled in (ROGUE_SCENARIO_DIR, ... definitions): running
///     the program from its build tree. A program of a user's own that defines none of them
///     finds the data by 1 to 3 only (and names scenarios by their files).
/// The plotting interpreter: `$ROGUE_PYTHON`, else the one CMake found when it configured the
/// build (ROGUE_PYTHON_DEFAULT, a python3 that imports matplotlib), else tools/python.sh searches.

#include "rogue/base/cxx20.hpp"  // first: a build below C++20 stops with one clear message

#include <cctype>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <system_error>

// The build tree's data directories, compiled in by our build (rogue_examples); empty elsewhere.
#ifndef ROGUE_SCENARIO_DIR
#define ROGUE_SCENARIO_DIR ""
#endif
#ifndef ROGUE_CONTROLLER_DIR
#define ROGUE_CONTROLLER_DIR ""
#endif
#ifndef ROGUE_TOOLS_DIR
#define ROGUE_TOOLS_DIR ""
#endif

namespace rogue::cli {

// (No namespace `detail` here: inside rogue::cli it would hide rogue::detail.)

/// `$name` when it is set and not empty, else null.
inline const char* env_or_null(const char* name) {
  const char* v = std::getenv(name);
  return v && *v ? v : nullptr;
}

/// The directory `sub` of the program's data (scenarios, controllers, tools), by the order above;
/// `own_variable` may be null (no variable of its own).
inline std::string find_data_dir(const char* own_variable, const char* sub,
                                 const char* build_tree) {
  if (const char* dir = own_variable ? env_or_null(own_variable) : nullptr) return dir;
  if (const char* root = env_or_null("ROGUE_DATA_DIR"))
    return (std::filesystem::path(root) / sub).string();
  std::error_code ec;
  const auto exe = std::filesystem::read_symlink("/proc/self/exe", ec);
  if (!ec) {
    const auto installed = exe.parent_path().parent_path() / "share" / "rogue" / sub;
    if (std::filesystem::is_directory(installed, ec)) return installed.string();
  }
  return build_tree;
}

/// The directory of the built-in scenarios (see the lookup order above).
inline std::string scenario_dir() {
  return find_data_dir("ROGUE_SCENARIO_DIR", "scenarios", ROGUE_SCENARIO_DIR);
}

/// The directory of the shipped policies (see the lookup order above).
inline std::string controller_dir() {
  return find_data_dir("ROGUE_CONTROLLER_DIR", "controllers", ROGUE_CONTROLLER_DIR);
}

/// The directory of the plotting tools (plot_*.py, python.sh; see the lookup order above).
inline std::string tools_dir() {
  return find_data_dir(nullptr, "tools", ROGUE_TOOLS_DIR);
}

/// The python3 the plotting tools run with: `$ROGUE_PYTHON`, else the configured one; empty when
/// neither is known (tools/python.sh then searches at run time).
inline std::string python_interpreter() {
  if (const char* py = env_or_null("ROGUE_PYTHON")) return py;
#ifdef ROGUE_PYTHON_DEFAULT
  return ROGUE_PYTHON_DEFAULT;
#else
  return {};
#endif
}

/// `name` (a scenario's or robot's, as a file gave it) made safe as part of a file name: every
/// character but letters, digits, '-' and '_' becomes '_', so that `name: ../../x` or a '/' in it
/// cannot put a file outside the folder it is written to; empty becomes "_".
inline std::string file_name_part(std::string name) {
  for (char& ch : name)
    if (!std::isalnum(static_cast<unsigned char>(ch)) && ch != '-' && ch != '_') ch = '_';
  return name.empty() ? std::string("_") : name;
}

}  // namespace rogue::cli
