# errand_arena: RoboCup@Home arena data import and procedural homes.
set(arena_sources robocup_files.cpp floor_plan.cpp home_grid.cpp property_table.cpp home_builder.cpp robocup_import.cpp home_generator.cpp)
errand_module(arena SOURCES ${arena_sources}
  DEPENDS errand::common errand::knowledge errand::world nlohmann_json::nlohmann_json yaml-cpp)

errand_tests(arena
  SOURCES tests/robocup_files_test.cpp tests/floor_plan_test.cpp tests/robocup_import_test.cpp
          tests/home_generator_test.cpp tests/shipped_worlds_test.cpp
  DEPENDS errand::arena GTest::gmock)
