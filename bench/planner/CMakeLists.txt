errand_benchmark(planner SOURCES planner_bench.cpp DEPENDS errand::planner)
target_include_directories(bench_planner PRIVATE ${PROJECT_SOURCE_DIR}/src/planner/tests)
target_compile_options(bench_planner PRIVATE -Wno-missing-field-initializers)
