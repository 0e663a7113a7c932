add_subdirectory(apps)

# An OMPL user's kinodynamic car with our planners swapped in (built when OMPL is found).
if(ROGUE_HAS_OMPL)
  add_executable(rogue_ompl_car ompl/kinodynamic_car.cpp)
  target_link_libraries(rogue_ompl_car PRIVATE rogue::ompl rogue_project_options)
endif()
