#pragma once
/// \file
/// The Expansion role, its request and its candidates: defined in concepts/expansion.hpp (this
/// header keeps existing includes working and brings what the expansions of this folder use).

#include "rogue/base/cxx20.hpp"  // first: a build below C++20 stops with one clear message

#include "rogue/concepts/expansion.hpp"
#include "rogue/problem/budget.hpp"
#include "rogue/problem/solution.hpp"
#include "rogue/propagation/propagator.hpp"
