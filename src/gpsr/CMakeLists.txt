# errand_gpsr: the RoboCup@Home GPSR test on the simulated robot (`errand eval gpsr`): the 2026
# score sheet (pure logic) and the run of a whole test.
set(gpsr_sources score_sheet.cpp gpsr_test.cpp)
set(gpsr_dependencies errand::simulation errand::planner errand::sim errand::language errand::world errand::knowledge
    errand::common nlohmann_json::nlohmann_json)
# GPSR tests are judged by errand's referee (src/referee).
list(APPEND gpsr_sources referee_judge.cpp)
list(APPEND gpsr_dependencies errand::referee)
errand_module(gpsr SOURCES ${gpsr_sources} DEPENDS ${gpsr_dependencies})

file(GLOB gpsr_test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/tests/*_test.cpp)
if(gpsr_test_sources)
  errand_tests(gpsr SOURCES ${gpsr_test_sources} DEPENDS errand::gpsr)
endif()
