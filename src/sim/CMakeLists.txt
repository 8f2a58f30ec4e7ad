# errand_sim: the simulated robot (ground-truth world, sim tasks for every task type, faults).
errand_module(sim
  SOURCES config.cpp grid_planner.cpp body.cpp sim_task.cpp sim_tasks.cpp simulated_robot.cpp
  DEPENDS errand::tasks errand::transport errand::world errand::knowledge errand::common yaml-cpp)
target_include_directories(errand_sim PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})

errand_tests(sim
  SOURCES tests/grid_planner_test.cpp tests/config_test.cpp tests/sim_tasks_test.cpp
          tests/stop_test.cpp tests/faults_test.cpp tests/wave_task_test.cpp tests/shipped_worlds_test.cpp
  DEPENDS errand::sim errand::transport)
target_include_directories(errand_sim_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
