// The learning bodies of cli_consumer's robot (rogue/cli/instantiate.hpp).
#include <rogue/cli/instantiate.hpp>
#include <rogue/cli/learning_bodies.hpp>

#include "hover_robot.hpp"

ROGUE_CLI_LEARNING_BODIES(, HoverRobot)
