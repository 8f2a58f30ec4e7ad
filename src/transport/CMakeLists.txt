errand_module(transport
  SOURCES in_process.cpp skill_host.cpp
  DEPENDS errand::tasks)

errand_tests(transport
  SOURCES tests/in_process_test.cpp tests/skill_host_test.cpp
  DEPENDS errand::transport)
