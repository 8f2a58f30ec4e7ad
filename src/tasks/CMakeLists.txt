errand_module(tasks
  SOURCES messages.cpp parameters.cpp clock.cpp task.cpp registry.cpp config.cpp skill_server.cpp runner.cpp
  DEPENDS errand::common yaml-cpp)

errand_tests(tasks
  SOURCES tests/task_state_machine_test.cpp tests/registry_test.cpp tests/skill_server_test.cpp
          tests/config_test.cpp tests/clock_runner_test.cpp tests/parameters_test.cpp
  DEPENDS errand::tasks GTest::gmock)
