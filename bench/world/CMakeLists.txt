# Benchmarks of the world module; figures go into docs/performance.md ("Semantic map").
errand_benchmark(world SOURCES world_bench.cpp DEPENDS errand::world)
target_compile_definitions(bench_world PRIVATE ERRAND_DATA_DIR="${PROJECT_SOURCE_DIR}/data")
errand_benchmark(world_segmentation SOURCES segmentation_bench.cpp DEPENDS errand::world)
