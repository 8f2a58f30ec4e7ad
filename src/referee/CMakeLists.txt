# errand_referee: the honest judge of `errand eval run`, the GPSR test and the studio. It sets a
# scenario up from the frames a command was meant to have (the ground truth differs from the
# robot's map), and afterwards checks every frame against the ground truth and the robot's own
# record of what it did and said, never against the planner's verdict.
errand_module(referee SOURCES scenario.cpp scramble.cpp checks.cpp judge.cpp mutate.cpp evaluation.cpp corpus.cpp scene.cpp
  DEPENDS errand::simulation errand::planner errand::sim errand::language errand::world errand::knowledge errand::common
          nlohmann_json::nlohmann_json)
errand_tests(referee SOURCES tests/checks_test.cpp tests/scenario_test.cpp tests/corpus_test.cpp
  DEPENDS errand::referee)
