# errand_gpsr: the RoboCup@Home GPSR test on the simulated robot (`errand eval gpsr`): the 2026
# score sheet (pure logic) and the run of a whole test.
errand_module(gpsr SOURCES score_sheet.cpp DEPENDS errand::common)

file(GLOB gpsr_test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/tests/*_test.cpp)
if(gpsr_test_sources)
  errand_tests(gpsr SOURCES ${gpsr_test_sources} DEPENDS errand::gpsr)
endif()
