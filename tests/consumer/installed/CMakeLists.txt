cmake_minimum_required(VERSION 3.20)
project(rogue_consumer_installed LANGUAGES CXX)
find_package(rogue 0.1 REQUIRED)
add_executable(consumer ../consumer.cpp)
target_link_libraries(consumer PRIVATE rogue::rogue)
add_executable(rogue_tree_consumer ../rogue_tree_consumer.cpp)
target_link_libraries(rogue_tree_consumer PRIVATE rogue::io)
# The OMPL adapter, when rogue was installed with it and OMPL is found here.
if(TARGET rogue::ompl)
  add_executable(ompl_consumer ../ompl_consumer.cpp)
  target_link_libraries(ompl_consumer PRIVATE rogue::ompl)
endif()
# The rogue program over a robot of the consumer's own (rogue::cli), when CLI11 is found.
if(TARGET rogue::cli)
  # In five units (rogue/cli/instantiate.hpp): the robot's planners, roadmap and learning commands
  # apart from the commands' wiring, so that none needs much compiler memory.
  add_executable(cli_consumer ../cli_consumer.cpp ../cli_consumer_planning.cpp
                              ../cli_consumer_roadmap.cpp ../cli_consumer_learning.cpp
                              ../cli_consumer_check.cpp)
  target_link_libraries(cli_consumer PRIVATE rogue::cli)
endif()
