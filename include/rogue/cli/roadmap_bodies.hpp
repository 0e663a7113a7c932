#pragma once
/// \file
/// What ROGUE_CLI_ROADMAP_BODIES (cli/instantiate.hpp) instantiates: a robot's roadmap for a run
/// and for the suite, roadmap build and update, naive and bound; include it in the unit that
/// compiles them.

#include "rogue/base/cxx20.hpp"  // first: a build below C++20 stops with one clear message

#include "rogue/cli/commands/bound.hpp"
#include "rogue/cli/commands/common.hpp"
#include "rogue/cli/commands/naive.hpp"
#include "rogue/cli/commands/roadmap.hpp"
#include "rogue/cli/suite.hpp"
