find_package(CLI11 REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(Threads REQUIRED)

add_executable(rogue_cli rogue_main.cpp)
set_target_properties(rogue_cli PROPERTIES OUTPUT_NAME rogue)
target_link_libraries(rogue_cli PRIVATE rogue_examples CLI11::CLI11 nlohmann_json::nlohmann_json
                      Threads::Threads)
