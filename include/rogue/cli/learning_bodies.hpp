#pragma once
/// \file
/// What ROGUE_CLI_LEARNING_BODIES (cli/instantiate.hpp) instantiates: a robot's train, controller
/// eval and baseline; include it in the unit that compiles them.

#include "rogue/base/cxx20.hpp"  // first: a build below C++20 stops with one clear message

#include "rogue/cli/baseline.hpp"
#include "rogue/cli/commands/controller.hpp"
#include "rogue/cli/commands/train.hpp"
