cmake_minimum_required(VERSION 3.20)
project(rogue_consumer_subdirectory LANGUAGES CXX)
add_subdirectory(${ROGUE_SOURCE_DIR} rogue)
if(TARGET rogue_tests OR TARGET rogue_cli)
  message(FATAL_ERROR "rogue built its own tests or programs inside a parent project")
endif()
add_executable(consumer ../consumer.cpp)
target_link_libraries(consumer PRIVATE rogue::rogue)
add_executable(rogue_tree_consumer ../rogue_tree_consumer.cpp)
target_link_libraries(rogue_tree_consumer PRIVATE rogue::io)
# The rogue program over a robot of the consumer's own (rogue::cli), when CLI11 is found.
if(TARGET rogue::cli)
  # In five units (rogue/cli/instantiate.hpp): the robot's planners, roadmap and learning commands
  # apart from the commands' wiring, so that none needs much compiler memory.
  add_executable(cli_consumer ../cli_consumer.cpp ../cli_consumer_planning.cpp
                              ../cli_consumer_roadmap.cpp ../cli_consumer_learning.cpp
                              ../cli_consumer_check.cpp)
  target_link_libraries(cli_consumer PRIVATE rogue::cli)
endif()
