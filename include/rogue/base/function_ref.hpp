#pragma once
/// \file
/// rogue::FunctionRef<R(Args...)>: a non-owning, type-erased reference to a callable.

#include "rogue/base/cxx20.hpp"  // first: a build below C++20 stops with one clear message

#include <concepts>
#include <type_traits>
#include <utility>

namespace rogue {

/// A non-owning reference to a callable, valid while the callable lives (what C++26's
/// std::function_ref is): e.g. the per-model part of a Dynobench check is four of them, so the
/// rules are compiled once for all models (io/dynobench_check.hpp).
template <class Signature>
class FunctionRef;
template <class R, class... Args>
class FunctionRef<R(Args...)> {
 public:
  template <class F>
  requires(!std::same_as<std::remove_cvref_t<F>, FunctionRef>)
      FunctionRef(F& f)  // NOLINT: implicit, as a reference
      : object_(static_cast<const void*>(&f)), call_([](const void* o, Args... a) -> R {
          return (*static_cast<const F*>(o))(std::forward<Args>(a)...);
        }) {}
  R operator()(Args... a) const { return call_(object_, std::forward<Args>(a)...); }

 private:
  const void* object_;
  R (*call_)(const void*, Args...);
};

}  // namespace rogue
