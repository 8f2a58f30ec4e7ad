# The parser's speed: commands per second, and the time to build the lexicon.
errand_benchmark(language SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/parser_bench.cpp DEPENDS errand::language nlohmann_json::nlohmann_json)
