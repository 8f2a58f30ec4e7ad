# Speed of the arena module: importing a RoboCup arena and generating big homes.
errand_benchmark(arena SOURCES arena_bench.cpp DEPENDS errand::arena)
target_compile_definitions(bench_arena PRIVATE ERRAND_DATA_DIR="${PROJECT_SOURCE_DIR}/data")
