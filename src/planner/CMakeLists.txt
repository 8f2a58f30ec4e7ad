# errand_planner: verifies and completes task frames against the robot's map and knowledge, runs
# them through the transport, recovers from failures and reports (docs/planner.md).
set(planner_dependencies errand::tasks errand::transport errand::world errand::knowledge errand::common
    yaml-cpp nlohmann_json::nlohmann_json fmt::fmt)
if(TARGET errand_language)
  list(APPEND planner_dependencies errand::language)
endif()
errand_module(planner
  SOURCES config.cpp describe.cpp events.cpp frame_json.cpp interleave.cpp plan_builder.cpp report.cpp task_planner.cpp world_map_view.cpp
  DEPENDS ${planner_dependencies})
if(NOT TARGET errand_language)
  # The frames are plain data in a header; the parser library may not be built yet.
  target_include_directories(errand_planner PUBLIC ${PROJECT_SOURCE_DIR}/src/language/include)
endif()

file(GLOB planner_test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/tests/*_test.cpp)
if(planner_test_sources)
  set(planner_test_dependencies errand::planner)
  # End-to-end tests drive the simulated robot; only tests may link it (the planner never does).
  if(TARGET errand_sim)
    list(APPEND planner_test_dependencies errand::sim)
  endif()
  errand_tests(planner SOURCES ${planner_test_sources} DEPENDS ${planner_test_dependencies})
  # Tests build frames with designated initializers naming only the fields they need.
  target_compile_options(errand_planner_tests PRIVATE -Wno-missing-field-initializers)
  if(TARGET errand_sim)
    target_compile_definitions(errand_planner_tests PRIVATE ERRAND_HAVE_SIM=1)
  endif()
endif()
