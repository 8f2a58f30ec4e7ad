errand_module(knowledge
  SOURCES knowledge_base.cpp yaml_format.cpp inflection.cpp wordnet.cpp
  DEPENDS errand::common yaml-cpp)

errand_tests(knowledge
  SOURCES tests/queries_test.cpp
  DEPENDS errand::knowledge)
