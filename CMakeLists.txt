cmake_minimum_required(VERSION 3.20)
# The version is written once, in include/rogue/version.hpp; the CMake package, rogue.pc and the
# .deb take it from there.
file(READ ${CMAKE_CURRENT_SOURCE_DIR}/include/rogue/version.hpp rogue_version_header)
foreach(part MAJOR MINOR PATCH)
  if(NOT rogue_version_header MATCHES "#define ROGUE_VERSION_${part} ([0-9]+)")
    message(FATAL_ERROR "include/rogue/version.hpp: no '#define ROGUE_VERSION_${part} N' line")
  endif()
  set(rogue_version_${part} ${CMAKE_MATCH_1})
endforeach()
project(rogue VERSION ${rogue_version_MAJOR}.${rogue_version_MINOR}.${rogue_version_PATCH}
        LANGUAGES CXX
        DESCRIPTION "Roadmaps with Gaps over Controllers: kinodynamic motion planning")

# Tests, examples and benchmarks are ours to build only when rogue is the top-level project;
# a parent project that pulls rogue in with add_subdirectory gets just the library target.
if(CMAKE_SOURCE_DIR STREQUAL PROJECT_SOURCE_DIR)
  set(ROGUE_IS_TOP_LEVEL ON)
else()
  set(ROGUE_IS_TOP_LEVEL OFF)
endif()
option(ROGUE_BUILD_TESTS "Build the rogue test suite" ${ROGUE_IS_TOP_LEVEL})
option(ROGUE_BUILD_EXAMPLES "Build the example systems and the rogue program" ${ROGUE_IS_TOP_LEVEL})
option(ROGUE_BUILD_BENCHMARKS "Build the Google Benchmark micro-benchmarks" ${ROGUE_IS_TOP_LEVEL})
option(ROGUE_NATIVE "Compile our own programs with -march=native (never imposed on the library target)" OFF)
option(ROGUE_SANITIZE "Build our own targets with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)

include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(Boost 1.74 REQUIRED)  # Boost.Graph is header-only for what we use
find_package(yaml-cpp REQUIRED)         # rogue::io: scenario and Dynobench files
find_package(nlohmann_json 3 REQUIRED)  # rogue::io: plan and result records

# rogue::rogue: everything but the file formats (include/rogue/ below io/, docs/architecture.md);
# Eigen and Boost only.
add_library(rogue INTERFACE)
add_library(rogue::rogue ALIAS rogue)
target_compile_features(rogue INTERFACE cxx_std_20)
target_include_directories(rogue INTERFACE
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(rogue INTERFACE Eigen3::Eigen Boost::headers)
# rogue::io: the file formats (include/rogue/io/): scenario YAML, Dynobench problems, models and
# trajectories, plans and run records. Brings yaml-cpp and nlohmann-json.
add_library(rogue_io INTERFACE)
add_library(rogue::io ALIAS rogue_io)
set_target_properties(rogue_io PROPERTIES EXPORT_NAME io)
target_link_libraries(rogue_io INTERFACE rogue yaml-cpp nlohmann_json::nlohmann_json)
# rogue::cli: the `rogue` program as a library over a list of robots (include/rogue/cli/,
# rogue::cli::main<Robots...>): rogue::io, CLI11 and threads. Only where CLI11 is found.
find_package(CLI11 CONFIG QUIET)
find_package(Threads REQUIRED)
if(TARGET CLI11::CLI11)
  add_library(rogue_cli_lib INTERFACE)
  add_library(rogue::cli ALIAS rogue_cli_lib)
  set_target_properties(rogue_cli_lib PROPERTIES EXPORT_NAME cli)
  target_link_libraries(rogue_cli_lib INTERFACE rogue_io CLI11::CLI11 Threads::Threads)
  set(ROGUE_HAS_CLI ON)
else()
  message(STATUS "rogue: CLI11 not found, rogue::cli and the rogue program are skipped "
                 "(apt-get install libcli11-dev)")
endif()

# Optional: the MuJoCo adapter (include/rogue/mujoco/) is usable when MuJoCo is found. It is a
# separate target so that users who do not want MuJoCo never link it.
find_package(mujoco QUIET)
if(TARGET mujoco::mujoco)
  add_library(rogue_mujoco INTERFACE)
  add_library(rogue::mujoco ALIAS rogue_mujoco)
  target_link_libraries(rogue_mujoco INTERFACE rogue mujoco::mujoco)
  target_compile_definitions(rogue_mujoco INTERFACE ROGUE_HAS_MUJOCO=1)
  set(ROGUE_HAS_MUJOCO ON)
  set(rogue_mujoco_built)
  if(ROGUE_BUILD_TESTS)
    list(APPEND rogue_mujoco_built tests)
  endif()
  if(ROGUE_BUILD_EXAMPLES)
    list(APPEND rogue_mujoco_built examples)
  endif()
  if(rogue_mujoco_built)
    list(JOIN rogue_mujoco_built " and " rogue_mujoco_built)
    message(STATUS "rogue: MuJoCo ${mujoco_VERSION} found, building the MuJoCo adapter's ${rogue_mujoco_built}")
  else()
    message(STATUS "rogue: MuJoCo ${mujoco_VERSION} found, the rogue::mujoco target is available")
  endif()
else()
  set(ROGUE_HAS_MUJOCO OFF)
  message(STATUS "rogue: MuJoCo not found, the MuJoCo adapter is skipped")
endif()

# Optional: the OMPL adapter (include/rogue/ompl/): our planners as ompl::base::Planners over an
# ompl::control::SpaceInformation. OMPL 1.5 exports variables, not a target, so rogue::ompl carries
# its include directories (as system headers: they do not pass our warnings) and libraries.
option(ROGUE_WITH_OMPL "Build the OMPL adapter when OMPL is found (OFF skips it and its tests)" ON)
if(ROGUE_WITH_OMPL)
  find_package(ompl QUIET)
endif()
if(ROGUE_WITH_OMPL AND OMPL_FOUND)
  add_library(rogue_ompl INTERFACE)
  add_library(rogue::ompl ALIAS rogue_ompl)
  # Only libompl itself: OMPL_LIBRARIES also names Boost.Filesystem/System and ODE, which
  # libompl.so links already and whose -dev packages Debian's libompl-dev does not install.
  find_library(ROGUE_OMPL_LIBRARY NAMES ompl PATHS ${OMPL_LIBRARY_DIRS} NO_DEFAULT_PATH)
  mark_as_advanced(ROGUE_OMPL_LIBRARY)
  target_link_libraries(rogue_ompl INTERFACE rogue "$<BUILD_INTERFACE:${ROGUE_OMPL_LIBRARY}>")
  target_include_directories(rogue_ompl SYSTEM INTERFACE "$<BUILD_INTERFACE:${OMPL_INCLUDE_DIRS}>")
  target_compile_definitions(rogue_ompl INTERFACE ROGUE_HAS_OMPL=1)
  set(ROGUE_HAS_OMPL ON)
  message(STATUS "rogue: OMPL ${OMPL_VERSION} found, building the OMPL adapter (rogue::ompl)")
else()
  set(ROGUE_HAS_OMPL OFF)
  message(STATUS "rogue: OMPL not found, the OMPL adapter is skipped (apt-get install libompl-dev)")
endif()

# Optional: roadmap builds shared out over MPI ranks (include/rogue/mpi/), built when MPI (its C
# API) is found (Debian: libopenmpi-dev openmpi-bin). A separate target, so that nobody links
# MPI who does not ask for it.
option(ROGUE_WITH_MPI "Build the MPI roadmap builder when MPI is found" ON)
if(ROGUE_WITH_MPI)
  set(MPI_CXX_SKIP_MPICXX ON)  # the C API only: MPI's C++ bindings are deprecated
  find_package(MPI QUIET COMPONENTS CXX)
endif()
if(ROGUE_WITH_MPI AND MPI_CXX_FOUND)
  add_library(rogue_mpi INTERFACE)
  add_library(rogue::mpi ALIAS rogue_mpi)
  target_link_libraries(rogue_mpi INTERFACE rogue MPI::MPI_CXX)
  target_compile_definitions(rogue_mpi INTERFACE ROGUE_HAS_MPI=1)
  set(ROGUE_HAS_MPI ON)
  message(STATUS "rogue: MPI ${MPI_CXX_VERSION} found, building the MPI roadmap builder (rogue::mpi)")
else()
  set(ROGUE_HAS_MPI OFF)
  message(STATUS "rogue: MPI not found, the MPI roadmap builder is skipped (apt-get install libopenmpi-dev openmpi-bin)")
endif()

# ---- install + export -------------------------------------------------------------------------
install(DIRECTORY include/rogue DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(TARGETS rogue rogue_io EXPORT rogueTargets)
set(ROGUE_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/rogue)
install(EXPORT rogueTargets NAMESPACE rogue:: DESTINATION ${ROGUE_CMAKE_DIR})
if(ROGUE_HAS_CLI)
  install(TARGETS rogue_cli_lib EXPORT rogueCliTargets)
  install(EXPORT rogueCliTargets NAMESPACE rogue:: DESTINATION ${ROGUE_CMAKE_DIR})
endif()
if(ROGUE_HAS_MUJOCO)
  set_target_properties(rogue_mujoco PROPERTIES EXPORT_NAME mujoco)
  install(TARGETS rogue_mujoco EXPORT rogueMujocoTargets)
  install(EXPORT rogueMujocoTargets NAMESPACE rogue:: DESTINATION ${ROGUE_CMAKE_DIR})
endif()
if(ROGUE_HAS_OMPL)
  # OMPL's paths are added by rogueConfig.cmake from the consumer's own find_package(ompl).
  set_target_properties(rogue_ompl PROPERTIES EXPORT_NAME ompl)
  install(TARGETS rogue_ompl EXPORT rogueOmplTargets)
  install(EXPORT rogueOmplTargets NAMESPACE rogue:: DESTINATION ${ROGUE_CMAKE_DIR})
endif()
if(ROGUE_HAS_MPI)
  set_target_properties(rogue_mpi PROPERTIES EXPORT_NAME mpi)
  install(TARGETS rogue_mpi EXPORT rogueMpiTargets)
  install(EXPORT rogueMpiTargets NAMESPACE rogue:: DESTINATION ${ROGUE_CMAKE_DIR})
endif()
# pkg-config: relocatable (the prefix is found from the file's own place, ${pcfiledir}), in
# share/ because the library is header-only; rogue.pc brings eigen3, rogue-io.pc adds yaml-cpp and
# nlohmann_json.
configure_file(cmake/rogue.pc.in ${PROJECT_BINARY_DIR}/rogue.pc @ONLY)
configure_file(cmake/rogue-io.pc.in ${PROJECT_BINARY_DIR}/rogue-io.pc @ONLY)
install(FILES ${PROJECT_BINARY_DIR}/rogue.pc ${PROJECT_BINARY_DIR}/rogue-io.pc
        DESTINATION ${CMAKE_INSTALL_DATADIR}/pkgconfig)
install(FILES LICENSE NOTICE DESTINATION ${CMAKE_INSTALL_DATADIR}/doc/rogue)
configure_package_config_file(cmake/rogueConfig.cmake.in
  ${PROJECT_BINARY_DIR}/rogueConfig.cmake INSTALL_DESTINATION ${ROGUE_CMAKE_DIR})
write_basic_package_version_file(${PROJECT_BINARY_DIR}/rogueConfigVersion.cmake
  COMPATIBILITY SameMinorVersion ARCH_INDEPENDENT)
install(FILES ${PROJECT_BINARY_DIR}/rogueConfig.cmake ${PROJECT_BINARY_DIR}/rogueConfigVersion.cmake
  DESTINATION ${ROGUE_CMAKE_DIR})

# ---- the Debian package: `cpack -G DEB` in the build directory --------------------------------
# Installs under /usr what `cmake --install` installs (headers, CMake package, rogue.pc, and with
# the examples the rogue program and share/rogue/). Depends on the -dev packages the headers
# include; the program's shared libraries are found by dpkg-shlibdeps.
if(ROGUE_IS_TOP_LEVEL)
  set(CPACK_PACKAGE_NAME rogue)
  set(CPACK_PACKAGE_VENDOR "the rogue authors")
  set(CPACK_PACKAGE_CONTACT "the rogue authors")
  set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "${PROJECT_DESCRIPTION}")
  set(CPACK_RESOURCE_FILE_LICENSE ${PROJECT_SOURCE_DIR}/LICENSE)
  set(CPACK_GENERATOR DEB)
  set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
  set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
  set(CPACK_DEBIAN_PACKAGE_SECTION devel)
  set(CPACK_DEBIAN_PACKAGE_DEPENDS
      "libeigen3-dev (>= 3.3), libboost-dev (>= 1.74), libyaml-cpp-dev, nlohmann-json3-dev (>= 3)")
  set(CPACK_DEBIAN_PACKAGE_SUGGESTS "libmujoco-dev, pkg-config")
  if(ROGUE_BUILD_EXAMPLES)
    set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
    set(CPACK_DEBIAN_PACKAGE_RECOMMENDS "python3-matplotlib, python3-yaml, python3-jsonschema")
  endif()
  include(CPack)
endif()

# ---- our own targets ---------------------------------------------------------------------------
if(ROGUE_IS_TOP_LEVEL)
  set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
  if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
    set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
  endif()
endif()

# Strict warnings, sanitizers and -march=native apply to our programs only, through this target.
add_library(rogue_project_options INTERFACE)
target_compile_options(rogue_project_options INTERFACE -Wall -Wextra -Wpedantic -Wshadow
  -Wnon-virtual-dtor -Wold-style-cast -Wcast-align -Woverloaded-virtual -Wconversion
  -Wno-sign-conversion -Werror=return-type)
if(ROGUE_NATIVE)
  target_compile_options(rogue_project_options INTERFACE -march=native)
endif()
if(ROGUE_SANITIZE)
  target_compile_options(rogue_project_options INTERFACE -fsanitize=address,undefined
    -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  target_link_options(rogue_project_options INTERFACE -fsanitize=address,undefined)
  # Tests that learn run a short training under the sanitizers (10x slower), see test_learning.cpp.
  target_compile_definitions(rogue_project_options INTERFACE ROGUE_SANITIZED=1)
endif()

# The python3 the rogue program's plotting tools run with: ROGUE_PYTHON if given, else the first
# candidate that imports what tools/ needs (the order of tools/python.sh: Debian's interpreter
# first). Empty when none does; the program then leaves the search to tools/python.sh at run time.
set(ROGUE_PYTHON "" CACHE FILEPATH "python3 for the plotting tools (default: the first with matplotlib)")
if(ROGUE_BUILD_EXAMPLES AND NOT ROGUE_PYTHON)
  find_program(ROGUE_PATH_PYTHON3 NAMES python3)
  mark_as_advanced(ROGUE_PATH_PYTHON3)
  foreach(py /usr/bin/python3 ${ROGUE_PATH_PYTHON3} /usr/local/bin/python3)
    if(EXISTS ${py})
      execute_process(COMMAND ${py} -c "import matplotlib, yaml, jsonschema"
                      RESULT_VARIABLE rc OUTPUT_QUIET ERROR_QUIET)
      if(rc EQUAL 0)
        set(ROGUE_PYTHON ${py} CACHE FILEPATH "python3 for the plotting tools" FORCE)
        break()
      endif()
    endif()
  endforeach()
endif()
if(ROGUE_BUILD_EXAMPLES)
  if(ROGUE_PYTHON)
    message(STATUS "rogue: plots drawn with ${ROGUE_PYTHON} (-DROGUE_PYTHON=... to choose)")
  else()
    message(STATUS "rogue: no python3 with matplotlib, yaml and jsonschema found; the program "
                   "leaves the search to tools/python.sh at run time (apt-get install "
                   "python3-matplotlib python3-yaml python3-jsonschema)")
  endif()
endif()

if(ROGUE_BUILD_TESTS OR ROGUE_BUILD_EXAMPLES OR ROGUE_BUILD_BENCHMARKS)
  # Example systems and scenarios are headers and data used by tests, apps and benchmarks alike.
  add_library(rogue_examples INTERFACE)
  target_include_directories(rogue_examples INTERFACE ${PROJECT_SOURCE_DIR}/examples)
  # The source tree's data, for programs run from the build tree; an installed program finds its
  # own copy first (include/rogue/cli/data_dirs.hpp).
  target_compile_definitions(rogue_examples INTERFACE
    ROGUE_SCENARIO_DIR="${PROJECT_SOURCE_DIR}/examples/scenarios"
    ROGUE_CONTROLLER_DIR="${PROJECT_SOURCE_DIR}/examples/controllers"
    ROGUE_TOOLS_DIR="${PROJECT_SOURCE_DIR}/tools"
    $<$<BOOL:${ROGUE_PYTHON}>:ROGUE_PYTHON_DEFAULT="${ROGUE_PYTHON}">)
  target_link_libraries(rogue_examples INTERFACE rogue::io rogue_project_options)
  if(ROGUE_HAS_CLI)
    target_link_libraries(rogue_examples INTERFACE rogue::cli)
  endif()
  if(ROGUE_HAS_MUJOCO)
    target_link_libraries(rogue_examples INTERFACE rogue::mujoco)
  endif()
endif()

if(ROGUE_BUILD_EXAMPLES)
  add_subdirectory(examples)
endif()
if(ROGUE_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(ROGUE_BUILD_BENCHMARKS)
  add_subdirectory(benchmarks)
endif()
