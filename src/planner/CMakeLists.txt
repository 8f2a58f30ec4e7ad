# errand_planner: verifies and completes task frames against the robot's map and knowledge, runs
# them through the transport, recovers from failures and reports (docs/planner.md).
# The planning rules of each task type that has them, one file per type (task_rules.hpp).
file(GLOB planner_rule_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/rules/*.cpp)
# And the rules of each type in a folder of its own (src/task_types/<type>/planning.cpp), listed
# by the build in task_type_rules.cpp.
errand_task_type_parts(planning.cpp planning)
errand_task_type_list(TEMPLATE task_type_rules.cpp.in OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/task_type_rules.cpp
  TYPES ${planning_types} DECLARE "TaskRules @type@_rules()" CALL "@type@_rules()")
errand_module(planner
  SOURCES config.cpp describe.cpp events.cpp interleave.cpp plan_builder.cpp report.cpp task_planner.cpp task_rules.cpp world_map_view.cpp
          ${planner_rule_sources} ${planning_files} ${CMAKE_CURRENT_BINARY_DIR}/task_type_rules.cpp
  DEPENDS errand::frames errand::tasks errand::transport errand::language errand::world errand::knowledge errand::common
          yaml-cpp nlohmann_json::nlohmann_json fmt::fmt)

file(GLOB planner_test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/tests/*_test.cpp)
errand_task_type_tests(planner planner_type_tests)
if(planner_test_sources)
  # End-to-end tests drive the simulated robot; only tests may link it (the planner never does).
  errand_tests(planner SOURCES ${planner_test_sources} ${planner_type_tests} DEPENDS errand::planner errand::sim)
  target_include_directories(errand_planner_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/tests)
  # Tests build frames with designated initializers naming only the fields they need.
  target_compile_options(errand_planner_tests PRIVATE -Wno-missing-field-initializers)
  target_compile_definitions(errand_planner_tests PRIVATE ERRAND_HAVE_SIM=1)
endif()
