# errand_referee: the honest judge of `errand eval run`, the GPSR test and the studio. It sets a
# scenario up from the frames a command was meant to have (the ground truth differs from the
# robot's map), and afterwards checks every frame against the ground truth and the robot's own
# record of what it did and said, never against the planner's verdict.
# The set-up of each task type, one file per type (scenario_builder.hpp, set_up_rules.cpp).
file(GLOB referee_set_up_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/set_up/*.cpp)
# And the set-up of each type in a folder of its own (src/task_types/<type>/set_up.cpp).
errand_task_type_parts(set_up.cpp set_up)
errand_task_type_list(TEMPLATE task_type_set_ups.cpp.in OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/task_type_set_ups.cpp
  TYPES ${set_up_types} DECLARE "SetUpRules @type@_set_up()" CALL "@type@_set_up()")
errand_module(referee SOURCES scenario.cpp set_up_rules.cpp scramble.cpp checks.cpp judge.cpp mutate.cpp evaluation.cpp corpus.cpp scene.cpp
          ${referee_set_up_sources} ${set_up_files} ${CMAKE_CURRENT_BINARY_DIR}/task_type_set_ups.cpp
  DEPENDS errand::simulation errand::planner errand::sim errand::language errand::world errand::knowledge errand::common
          nlohmann_json::nlohmann_json)
# The set-ups include the builder they share (scenario_builder.hpp), which is not public.
target_include_directories(errand_referee PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
errand_task_type_tests(referee referee_type_tests)
errand_tests(referee SOURCES tests/checks_test.cpp tests/scenario_test.cpp tests/corpus_test.cpp tests/set_up_rules_test.cpp
  ${referee_type_tests}
  DEPENDS errand::referee)
target_include_directories(errand_referee_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/tests)
