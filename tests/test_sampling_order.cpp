// The random controls a system samples do not depend on the compiler: a seed gives the same
// controls under g++ and clang++. (Draws made in one call's arguments are unsequenced: g++ made
// them last to first, clang++ first to last, so a seeded plan differed between them.)
#include <doctest/doctest.h>

#include "rogue/base/random.hpp"
#include "rogue/concepts/archetypes.hpp"
#include "rogue/systems/car.hpp"
#include "rogue/systems/dynobench/quad2d.hpp"
#include "rogue/systems/dynobench/unicycle1.hpp"

using namespace rogue;

TEST_CASE("sample_control draws a control's entries in one defined order, the last first") {
  for (std::uint64_t seed : {1u, 2u, 99u}) {
    CAPTURE(seed);
    {
      const archetype::System s;
      Rng rng(seed), ref(seed);
      const double u1 = ref.uniform(-1, 1);
      const double u0 = ref.uniform(-1, 1);
      CHECK(s.sample_control(rng) == archetype::System::Control(u0, u1));
    }
    {
      const Quad2d s;
      Rng rng(seed), ref(seed);
      const double f2 = ref.uniform(0.0, 1.3);
      const double f1 = ref.uniform(0.0, 1.3);
      CHECK(s.sample_control(rng) == Quad2d::Control(f1, f2));
    }
    {
      const Unicycle1 s;  // v0: v and omega in [-0.5, 0.5]
      Rng rng(seed), ref(seed);
      const double w = ref.uniform(-0.5, 0.5);
      const double v = ref.uniform(-0.5, 0.5);
      CHECK(s.sample_control(rng) == Unicycle1::Control(v, w));
    }
    {
      const Car s;
      Rng rng(seed), ref(seed);
      const double accel = ref.uniform(-0.2, 0.2);
      const double steering_rate = ref.uniform(-0.5, 0.5);
      CHECK(s.sample_control(rng) == Car::Control(steering_rate, accel));
    }
  }
}
