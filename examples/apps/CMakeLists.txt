find_package(CLI11 REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(Threads REQUIRED)

add_executable(rogue_cli rogue_main.cpp)
set_target_properties(rogue_cli PROPERTIES OUTPUT_NAME rogue)
target_link_libraries(rogue_cli PRIVATE rogue_examples CLI11::CLI11 nlohmann_json::nlohmann_json
                      Threads::Threads)
if(ROGUE_HAS_MPI)  # `mpirun -np N rogue roadmap build ...`
  target_link_libraries(rogue_cli PRIVATE rogue::mpi)
endif()

# The program and the data it reads, laid out as examples/planning/data_dirs.hpp looks for them
# next to the executable: bin/rogue, share/rogue/{scenarios,controllers,tools,systems}. The MuJoCo
# scenes include ../../systems/mujoco/*.xml, hence systems/ beside scenarios/.
install(TARGETS rogue_cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
set(rogue_data ${CMAKE_INSTALL_DATADIR}/rogue)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/examples/scenarios/ DESTINATION ${rogue_data}/scenarios)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/examples/systems/mujoco/
        DESTINATION ${rogue_data}/systems/mujoco FILES_MATCHING PATTERN "*.xml")
install(DIRECTORY ${PROJECT_SOURCE_DIR}/examples/controllers/ DESTINATION ${rogue_data}/controllers
        FILES_MATCHING PATTERN "*.weights" PATTERN "*.curve.csv" PATTERN "README.md")
# The plotting and record tools (the program runs plot_learning_curve.py through python.sh; bench
# names plot_suite.py for its figures).
install(PROGRAMS ${PROJECT_SOURCE_DIR}/tools/python.sh DESTINATION ${rogue_data}/tools)
file(GLOB rogue_tools_py ${PROJECT_SOURCE_DIR}/tools/plot_*.py)
install(FILES ${rogue_tools_py} ${PROJECT_SOURCE_DIR}/tools/run_record.py
              ${PROJECT_SOURCE_DIR}/tools/summarize_runs.py
              ${PROJECT_SOURCE_DIR}/tools/engine_calls_table.py
        DESTINATION ${rogue_data}/tools)
# run_record.py reads the schema at tools/../docs/, so the same layout holds under share/rogue.
install(FILES ${PROJECT_SOURCE_DIR}/docs/run_record.schema.json ${PROJECT_SOURCE_DIR}/docs/plan.schema.json
        DESTINATION ${rogue_data}/docs)
