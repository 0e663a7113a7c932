#include <rogue/planners/dirt.hpp>  // compiled with -std=c++17 by check_message.sh
