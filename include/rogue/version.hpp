#pragma once
/// \file
/// The library's version. This header is the one place the number is written: CMakeLists.txt
/// reads it for project(VERSION), so the CMake package, rogue.pc and the .deb cannot disagree.

/// Major version: incremented for changes that break users' code.
#define ROGUE_VERSION_MAJOR 0
/// Minor version: incremented for additions.
#define ROGUE_VERSION_MINOR 1
/// Patch version: incremented for fixes.
#define ROGUE_VERSION_PATCH 0

#define ROGUE_DETAIL_STRINGIFY2(x) #x
#define ROGUE_DETAIL_STRINGIFY(x) ROGUE_DETAIL_STRINGIFY2(x)
/// The version as "MAJOR.MINOR.PATCH".
#define ROGUE_VERSION                         \
  ROGUE_DETAIL_STRINGIFY(ROGUE_VERSION_MAJOR) \
  "." ROGUE_DETAIL_STRINGIFY(ROGUE_VERSION_MINOR) "." ROGUE_DETAIL_STRINGIFY(ROGUE_VERSION_PATCH)
