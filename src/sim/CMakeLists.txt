# errand_sim: the simulated robot (ground-truth world, sim tasks for every task type, faults).
# The skills of the task types in a folder of their own (src/task_types/<type>/skill.cpp).
errand_task_type_parts(skill.cpp skill)
errand_task_type_list(TEMPLATE task_type_skills.cpp.in OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/task_type_skills.cpp
  TYPES ${skill_types} DECLARE "void add_@type@_skill(tasks::TaskRegistry& registry, RobotBody& body)"
  CALL "&add_@type@_skill")
errand_module(sim
  SOURCES config.cpp grid_planner.cpp body.cpp sim_task.cpp sim_tasks.cpp simulated_robot.cpp
          ${skill_files} ${CMAKE_CURRENT_BINARY_DIR}/task_type_skills.cpp
  DEPENDS errand::tasks errand::transport errand::world errand::knowledge errand::common yaml-cpp)
target_include_directories(errand_sim PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})

errand_task_type_tests(sim sim_type_tests)
errand_tests(sim
  SOURCES tests/grid_planner_test.cpp tests/config_test.cpp tests/sim_tasks_test.cpp
          tests/stop_test.cpp tests/faults_test.cpp tests/wave_task_test.cpp tests/shipped_worlds_test.cpp
          ${sim_type_tests}
  DEPENDS errand::sim errand::transport)
target_include_directories(errand_sim_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/tests)
