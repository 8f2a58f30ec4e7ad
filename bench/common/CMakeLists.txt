errand_benchmark(common SOURCES progress_bench.cpp DEPENDS errand::common)
