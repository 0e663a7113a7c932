# Consumer tests: a project that uses rogue through find_package(rogue) after `cmake --install`,
# and one that uses add_subdirectory. Each configures, builds and runs a small planner program.
set(consumer_work ${CMAKE_CURRENT_BINARY_DIR}/work)
add_test(NAME consumer_find_package
  COMMAND ${CMAKE_COMMAND}
    -DROGUE_BUILD_DIR=${PROJECT_BINARY_DIR}
    -DCONSUMER_SOURCE=${CMAKE_CURRENT_SOURCE_DIR}/installed
    -DWORK=${consumer_work}/installed
    -DMODE=install
    -DREQUIRE_CLI=${ROGUE_HAS_CLI}
    -P ${CMAKE_CURRENT_SOURCE_DIR}/run_consumer.cmake)
add_test(NAME consumer_add_subdirectory
  COMMAND ${CMAKE_COMMAND}
    -DROGUE_SOURCE_DIR=${PROJECT_SOURCE_DIR}
    -DCONSUMER_SOURCE=${CMAKE_CURRENT_SOURCE_DIR}/subdirectory
    -DWORK=${consumer_work}/subdirectory
    -DMODE=subdirectory
    -DREQUIRE_CLI=${ROGUE_HAS_CLI}
    -P ${CMAKE_CURRENT_SOURCE_DIR}/run_consumer.cmake)
set_tests_properties(consumer_find_package consumer_add_subdirectory PROPERTIES TIMEOUT 600)

# The Debian package (cpack -G DEB), unpacked with dpkg-deb -x: the find_package consumer and a
# pkg-config one-file program build against it. Needs cpack, dpkg-deb, dpkg-shlibdeps (dpkg-dev)
# and pkg-config (tools/setup.sh installs them). About a minute, most of it the consumer's build.
find_program(ROGUE_DPKG_DEB dpkg-deb)
find_program(ROGUE_PKG_CONFIG pkg-config)
if(ROGUE_DPKG_DEB AND ROGUE_PKG_CONFIG)
  add_test(NAME consumer_deb
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/check_deb.sh ${PROJECT_BINARY_DIR} ${consumer_work}/deb
            ${PROJECT_VERSION})
  set_tests_properties(consumer_deb PROPERTIES TIMEOUT 600)
else()
  message(STATUS "rogue: no dpkg-deb or pkg-config, the consumer_deb test is skipped "
                 "(tools/setup.sh installs them)")
endif()
