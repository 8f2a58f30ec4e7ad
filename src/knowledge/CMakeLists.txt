errand_module(knowledge
  SOURCES knowledge_base.cpp yaml_format.cpp inflection.cpp wordnet.cpp
  DEPENDS errand::common yaml-cpp)

errand_tests(knowledge
  SOURCES
    tests/queries_test.cpp
    tests/properties_test.cpp
    tests/loader_errors_test.cpp
    tests/yaml_format_test.cpp
    tests/is_a_index_test.cpp
    tests/default_knowledge_test.cpp
    tests/wordnet_test.cpp
    tests/inflection_test.cpp
  DEPENDS errand::knowledge nlohmann_json::nlohmann_json)
