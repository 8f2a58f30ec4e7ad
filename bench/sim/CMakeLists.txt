errand_benchmark(sim SOURCES sim_bench.cpp DEPENDS errand::sim errand::transport)
target_include_directories(bench_sim PRIVATE ${PROJECT_SOURCE_DIR}/src/sim)
