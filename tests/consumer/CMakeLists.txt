# Consumer tests: a project that uses rogue through find_package(rogue) after `cmake --install`,
# and one that uses add_subdirectory. Each configures, builds and runs a small planner program.
set(consumer_work ${CMAKE_CURRENT_BINARY_DIR}/work)
add_test(NAME consumer_find_package
  COMMAND ${CMAKE_COMMAND}
    -DROGUE_BUILD_DIR=${PROJECT_BINARY_DIR}
    -DCONSUMER_SOURCE=${CMAKE_CURRENT_SOURCE_DIR}/installed
    -DWORK=${consumer_work}/installed
    -DMODE=install
    -P ${CMAKE_CURRENT_SOURCE_DIR}/run_consumer.cmake)
add_test(NAME consumer_add_subdirectory
  COMMAND ${CMAKE_COMMAND}
    -DROGUE_SOURCE_DIR=${PROJECT_SOURCE_DIR}
    -DCONSUMER_SOURCE=${CMAKE_CURRENT_SOURCE_DIR}/subdirectory
    -DWORK=${consumer_work}/subdirectory
    -DMODE=subdirectory
    -P ${CMAKE_CURRENT_SOURCE_DIR}/run_consumer.cmake)
set_tests_properties(consumer_find_package consumer_add_subdirectory PROPERTIES TIMEOUT 600)
