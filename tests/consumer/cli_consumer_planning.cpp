// The planning bodies of cli_consumer's robot (rogue/cli/instantiate.hpp).
#include <rogue/cli/instantiate.hpp>
#include <rogue/cli/run.hpp>

#include "hover_robot.hpp"

ROGUE_CLI_PLANNING_BODIES(, HoverRobot)
