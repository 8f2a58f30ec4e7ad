# errand generate: 10 000 commands on a procedural 1 000-room home, each parsed back.
errand_benchmark(generate SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/generate_bench.cpp
  DEPENDS errand::language errand::arena nlohmann_json::nlohmann_json)
