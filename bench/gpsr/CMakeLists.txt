# One GPSR test of three commands: CPU per test and the time interleaving saves against one by one.
errand_benchmark(gpsr SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/gpsr_bench.cpp DEPENDS errand::gpsr)
