errand_benchmark(tasks SOURCES state_machine_bench.cpp DEPENDS errand::tasks errand::transport)
