find_package(doctest REQUIRED)

# The library's tests: one program from every tests/test_*.cpp (each file is one unit;
# CONFIGURE_DEPENDS picks up new files). It links the library alone, not examples/: a library
# test that included the program's glue would not compile. The scenario files are data.
#
# ROGUE_LIBRARY_TESTS=OFF builds only the tests whose checks need an optimised build
# (test_learning.cpp: under the sanitizers its trainings run a tenth of the decisions and do not
# check the learning): CI (tools/run_tests.sh) builds and runs every other one once, under
# AddressSanitizer and UndefinedBehaviorSanitizer, and the optimised build for the program, the
# consumers, the benchmarks and the optional adapters' header checks (building them twice cost
# about 6 minutes).
#
# The tests of whole seeded plans on every Dynobench system (test_dynobench_planning.cpp: 48 s
# optimised, 330 s under the sanitizers) are left out of a sanitizer build (ROGUE_SANITIZE): the
# code they run is the planners', which the other tests run there.
option(ROGUE_LIBRARY_TESTS
       "Build all of the library's tests (OFF: test_learning.cpp and test_dynobench_planning.cpp only)" ON)
set(ROGUE_OPTIMISED_ONLY_TESTS "/test_dynobench_planning\\.cpp$")
file(GLOB ROGUE_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
if(NOT ROGUE_LIBRARY_TESTS)
  list(FILTER ROGUE_TEST_SOURCES INCLUDE REGEX "/test_learning\\.cpp$|${ROGUE_OPTIMISED_ONLY_TESTS}")
endif()
if(ROGUE_SANITIZE)
  list(FILTER ROGUE_TEST_SOURCES EXCLUDE REGEX "${ROGUE_OPTIMISED_ONLY_TESTS}")
endif()
add_executable(rogue_tests main.cpp ${ROGUE_TEST_SOURCES})
target_link_libraries(rogue_tests PRIVATE rogue::io rogue_project_options doctest::doctest)
if(ROGUE_HAS_MUJOCO)
  target_link_libraries(rogue_tests PRIVATE rogue::mujoco)
endif()
target_compile_definitions(rogue_tests PRIVATE
  ROGUE_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data"
  ROGUE_SCENARIO_DIR="${PROJECT_SOURCE_DIR}/examples/scenarios")
# One CTest entry per unit (file), so ctest -j runs units in parallel. (doctest_discover_tests
# mangles test names that contain brackets or commas.)
foreach(src IN LISTS ROGUE_TEST_SOURCES)
  get_filename_component(unit ${src} NAME_WE)
  add_test(NAME ${unit} COMMAND rogue_tests --source-file=*${unit}.cpp --no-version)
endforeach()

# Tests of the example programs' parts (learned controllers, MuJoCo robots, the CLI), separate.
file(GLOB ROGUE_CLI_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/test_*.cpp)
add_executable(rogue_cli_tests main.cpp ${ROGUE_CLI_TEST_SOURCES})
target_link_libraries(rogue_cli_tests PRIVATE rogue_examples doctest::doctest)
target_include_directories(rogue_cli_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
foreach(src IN LISTS ROGUE_CLI_TEST_SOURCES)
  get_filename_component(unit ${src} NAME_WE)
  add_test(NAME cli_${unit} COMMAND rogue_cli_tests --source-file=*${unit}.cpp --no-version)
endforeach()

# Every public header compiles on its own: tools/check_headers.sh (clang++ 14, syntax only, run by
# tools/run_tests.sh) checks the headers that need no optional package; the build checks the
# optional adapters' headers (rogue/mujoco, rogue/ompl, rogue/mpi, when their package is found),
# one generated translation unit each, and the umbrella header rogue/rogue.hpp (every other header
# in one g++ unit). Compile-only, so the sanitizer build skips it.
if(NOT ROGUE_SANITIZE)
set(ROGUE_CHECKED_HEADERS rogue/rogue.hpp)
foreach(adapter mujoco ompl mpi)
  string(TOUPPER ${adapter} ADAPTER)
  if(ROGUE_HAS_${ADAPTER})
    file(GLOB_RECURSE adapter_headers CONFIGURE_DEPENDS RELATIVE ${PROJECT_SOURCE_DIR}/include
         ${PROJECT_SOURCE_DIR}/include/rogue/${adapter}/*.hpp)
    list(APPEND ROGUE_CHECKED_HEADERS ${adapter_headers})
  endif()
endforeach()
set(ROGUE_HEADER_TUS)
foreach(header IN LISTS ROGUE_CHECKED_HEADERS)
  string(MAKE_C_IDENTIFIER ${header} id)
  set(tu ${CMAKE_CURRENT_BINARY_DIR}/self_contained/${id}.cpp)
  file(CONFIGURE OUTPUT ${tu} CONTENT "#include <${header}>\n#include <${header}>  // include guard works\n")
  list(APPEND ROGUE_HEADER_TUS ${tu})
endforeach()
# rogue/mpi/cli.hpp is the MPI build hook of cli/: it compiles with rogue::cli.
set(ROGUE_IO_HEADER_TUS ${ROGUE_HEADER_TUS})
list(FILTER ROGUE_IO_HEADER_TUS INCLUDE REGEX "/rogue_mpi_cli_[^/]*$")
list(FILTER ROGUE_HEADER_TUS EXCLUDE REGEX "/rogue_mpi_cli_[^/]*$")
if(ROGUE_IO_HEADER_TUS AND ROGUE_HAS_CLI)
  add_library(rogue_io_header_check OBJECT ${ROGUE_IO_HEADER_TUS})
  target_link_libraries(rogue_io_header_check PRIVATE rogue::io rogue::cli rogue::mpi
                        rogue_project_options)
endif()
add_library(rogue_header_check OBJECT ${ROGUE_HEADER_TUS})
target_link_libraries(rogue_header_check PRIVATE rogue::rogue rogue_project_options)
if(ROGUE_HAS_MUJOCO)
  target_link_libraries(rogue_header_check PRIVATE rogue::mujoco)
endif()
if(ROGUE_HAS_OMPL)
  target_link_libraries(rogue_header_check PRIVATE rogue::ompl)
endif()
if(ROGUE_HAS_MPI)
  target_link_libraries(rogue_header_check PRIVATE rogue::mpi)
endif()
endif()

# The OMPL adapter's tests: a program of their own, so that the library tests build without OMPL.
if(ROGUE_HAS_OMPL)
  add_executable(rogue_ompl_tests main.cpp ompl/test_ompl.cpp)
  target_link_libraries(rogue_ompl_tests PRIVATE rogue::ompl rogue::io rogue_project_options
                        doctest::doctest)
  target_compile_definitions(rogue_ompl_tests PRIVATE
    ROGUE_SCENARIO_DIR="${PROJECT_SOURCE_DIR}/examples/scenarios")
  foreach(suite ompl_planners ompl_rogue_tree)
    add_test(NAME ${suite} COMMAND rogue_ompl_tests --test-suite=${suite} --no-version)
  endforeach()
endif()

add_subdirectory(consumer)

find_package(Python3 REQUIRED COMPONENTS Interpreter)
# No header includes one of a higher layer (docs/architecture.md), nor, below io/, a file-format
# library.
add_test(NAME layers COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/tools/check_layers.py
                             ${PROJECT_SOURCE_DIR})

# Files that must not compile, each refused for its reason: the compiler's diagnostic must name
# the concept (tests/compile_fail/expect_compile_error.cmake). A Controller whose control has the
# wrong size is refused at the Controller concept (GCC: "satisfaction of 'Controller<...>'",
# Clang: "does not satisfy 'Controller'"), not deep inside Eigen.
add_test(NAME compile_fail_wrong_size_controller
  COMMAND ${CMAKE_COMMAND} -DCXX=${CMAKE_CXX_COMPILER}
          -DSOURCE=${CMAKE_CURRENT_SOURCE_DIR}/compile_fail/wrong_size_controller.cpp
          "-DINCLUDES=${PROJECT_SOURCE_DIR}/include;$<TARGET_PROPERTY:Eigen3::Eigen,INTERFACE_INCLUDE_DIRECTORIES>"
          "-DEXPECT=satisfaction of [^A-Za-z]*Controller<|not satisfy [^A-Za-z]*Controller[^A-Za-z]|.Controller<[^>]*>. evaluated to false"
          -P ${CMAKE_CURRENT_SOURCE_DIR}/compile_fail/expect_compile_error.cmake)

# README's C++ snippets are lines of test files that CI compiles.
add_test(NAME readme_snippets
  COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/tools/check_readme_snippets.py
          ${PROJECT_SOURCE_DIR})

# docs/headers.md names every public header (tools/list_headers.py writes it); docs/install.md
# every build option and target.
add_test(NAME headers_doc
  COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/tools/list_headers.py --check)
add_test(NAME build_options_doc
  COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/tools/check_build_options.py
          ${PROJECT_SOURCE_DIR})
# tools/run_record.py and the schemas, offline and without the program: lengths, relative $ref.
add_test(NAME run_record_tool
  COMMAND bash ${PROJECT_SOURCE_DIR}/tools/python.sh ${PROJECT_SOURCE_DIR}/tools/test_run_record.py)
# tools/dynobench_table.py on a hand-written run folder, and docs/data/dynobench_published*.csv.
add_test(NAME dynobench_table_tool
  COMMAND bash ${PROJECT_SOURCE_DIR}/tools/python.sh
          ${PROJECT_SOURCE_DIR}/tools/test_dynobench_table.py)
# Below C++20 the first error is rogue's one-line message (the build's compiler, Eigen found).
get_target_property(rogue_eigen_include_dirs Eigen3::Eigen INTERFACE_INCLUDE_DIRECTORIES)
add_test(NAME cxx20_message
  COMMAND bash ${PROJECT_SOURCE_DIR}/tests/cxx20/check_message.sh ${CMAKE_CXX_COMPILER}
          ${PROJECT_SOURCE_DIR}/include ${rogue_eigen_include_dirs})

# The benchmark-suite pipeline: `rogue bench --quick`, resume, figures (checks form, not speed).
if(TARGET rogue_cli)
  # The CLI's records are those it gave before the library took over its parts (iteration-capped
  # runs: exact apart from wall-clock fields).
  add_test(NAME cli_records
    COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/tools/check_cli_records.py
            $<TARGET_FILE:rogue_cli>)
  add_test(NAME run_record_schema
    COMMAND bash ${PROJECT_SOURCE_DIR}/tools/check_run_record_schema.sh $<TARGET_FILE:rogue_cli>
            ${CMAKE_CURRENT_BINARY_DIR}/run_record_schema)
  # The installed program from a moved prefix, the source tree out of its reach (needs the whole
  # build installed: it runs after the build, as ctest does).
  add_test(NAME install_prefix
    COMMAND bash ${PROJECT_SOURCE_DIR}/tools/check_install_prefix.sh ${PROJECT_BINARY_DIR}
            ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/install_prefix
            $<$<BOOL:${ROGUE_HAS_MUJOCO}>:mujoco>)
  set_tests_properties(install_prefix PROPERTIES TIMEOUT 300)
  add_test(NAME cli_dynobench
    COMMAND bash ${PROJECT_SOURCE_DIR}/tools/check_cli_dynobench.sh $<TARGET_FILE:rogue_cli>
            ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/cli_dynobench)
  add_test(NAME roadmap_update
    COMMAND bash ${PROJECT_SOURCE_DIR}/tools/check_roadmap_update.sh $<TARGET_FILE:rogue_cli>
            ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/roadmap_update)
  add_test(NAME baselines
    COMMAND bash ${PROJECT_SOURCE_DIR}/tools/check_baselines.sh $<TARGET_FILE:rogue_cli>
            ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/baselines)
  add_test(NAME demo_pictures
    COMMAND bash ${PROJECT_SOURCE_DIR}/tools/check_demo_pictures.sh $<TARGET_FILE:rogue_cli>
            ${CMAKE_CURRENT_BINARY_DIR}/demo_pictures)
  add_test(NAME demo_program
    COMMAND bash ${PROJECT_SOURCE_DIR}/tools/check_demo_program.sh $<TARGET_FILE:rogue_cli>
            $<TARGET_FILE:rogue_demo> ${CMAKE_CURRENT_BINARY_DIR}/demo_program)
  # Hostile inputs: each refused by name before any work (a few seconds).
  add_test(NAME cli_refusals
    COMMAND bash ${PROJECT_SOURCE_DIR}/tools/check_cli_refusals.sh $<TARGET_FILE:rogue_cli>
            ${CMAKE_CURRENT_BINARY_DIR}/cli_refusals)
  if(ROGUE_HAS_MPI)
    add_test(NAME mpi_roadmap_build
      COMMAND bash ${PROJECT_SOURCE_DIR}/tools/check_mpi_build.sh $<TARGET_FILE:rogue_cli>
              ${MPIEXEC_EXECUTABLE} ${CMAKE_CURRENT_BINARY_DIR}/mpi_roadmap_build)
    set_tests_properties(mpi_roadmap_build PROPERTIES TIMEOUT 300)
  endif()
  # Long work killed with SIGKILL at seeded moments, then resumed: no half-written file, the
  # resumed results equal an uninterrupted run's (roadmap build, train, bench; ~1 min).
  add_test(NAME kill_resume
    COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/tools/check_kill_resume.py
            $<TARGET_FILE:rogue_cli> ${CMAKE_CURRENT_BINARY_DIR}/kill_resume)
  set_tests_properties(kill_resume PROPERTIES TIMEOUT 300)
  add_test(NAME suite_quick
    COMMAND bash ${PROJECT_SOURCE_DIR}/tools/check_suite_quick.sh $<TARGET_FILE:rogue_cli>
            ${CMAKE_CURRENT_BINARY_DIR}/suite_quick)
endif()
