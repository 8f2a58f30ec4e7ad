# errand_language: from a command string to task frames, grounded in the loaded world.
set(language_sources
  src/vocabulary.cpp
  src/language_file.cpp
  src/lexicon.cpp
  src/parser.cpp
  src/readers/readers.cpp
  src/readers/answer.cpp
  src/readers/fetch.cpp
  src/readers/find.cpp
  src/readers/follow.cpp
  src/readers/greet.cpp
  src/readers/guide.cpp
  src/readers/hear.cpp
  src/readers/interruption.cpp
  src/readers/navigate.cpp
  src/readers/observation.cpp
  src/readers/place.cpp
  src/readers/talk.cpp
  src/readers/tell_info.cpp
  src/readers/wait.cpp
  src/json.cpp
  src/generator.cpp
  src/world_vocabulary_files.cpp
  src/world_vocabulary.cpp)
# The vocabulary of a world (vocabulary_from_world) reads the world and the knowledge base.
set(language_dependencies errand::frames errand::common errand::world errand::knowledge yaml-cpp
    nlohmann_json::nlohmann_json)
errand_module(language SOURCES ${language_sources} DEPENDS ${language_dependencies})

# A tool that maps a GPSR corpus onto another arena's entities (see docs/language.md).
add_executable(errand_map_corpus tools/map_corpus.cpp)
target_link_libraries(errand_map_corpus PRIVATE errand::language)

file(GLOB language_test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/tests/*_test.cpp)
errand_task_type_tests(language language_type_tests)
# The generator's tests parse back commands of a procedural home (errand::arena).
errand_tests(language SOURCES ${language_test_sources} ${language_type_tests} DEPENDS errand::language errand::arena)
target_include_directories(errand_language_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/tests)
