// `check` for cli_consumer's robot list (rogue/cli/instantiate.hpp).
#include <rogue/cli/commands/check_body.hpp>
#include <rogue/cli/instantiate.hpp>

#include "hover_robot.hpp"

ROGUE_CLI_CHECK_BODY(, HoverRobots)
