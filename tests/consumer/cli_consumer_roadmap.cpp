// The roadmap bodies of cli_consumer's robot (rogue/cli/instantiate.hpp).
#include <rogue/cli/instantiate.hpp>
#include <rogue/cli/roadmap_bodies.hpp>

#include "hover_robot.hpp"

ROGUE_CLI_ROADMAP_BODIES(, HoverRobot, rogue::cli::LocalRoadmapBuild)
