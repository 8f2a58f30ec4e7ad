errand_fuzzer(knowledge_yaml
  SOURCE knowledge_yaml_fuzzer.cpp
  DEPENDS errand::knowledge
  CORPUS ${CMAKE_CURRENT_SOURCE_DIR}/corpus/knowledge_yaml
  RUNS 10000)
