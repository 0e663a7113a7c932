#pragma once
/// \file
/// rogue is C++20 (concepts, designated initialisers): every public header includes this one
/// first, so that a build without -std=c++20 stops with one clear message instead of hundreds of
/// "'concept' does not name a type".

#if defined(_MSVC_LANG) && !defined(__clang__)
#define ROGUE_CPLUSPLUS _MSVC_LANG
#else
#define ROGUE_CPLUSPLUS __cplusplus
#endif
#if ROGUE_CPLUSPLUS < 202002L
#error \
    "rogue needs C++20: compile with -std=c++20 (CMake: link rogue::rogue, which asks for cxx_std_20)"
#endif
