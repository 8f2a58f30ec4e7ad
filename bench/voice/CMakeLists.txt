# Recognition speed: the real-time factor (CPU time of recognition / audio duration) on a
# handful of synthesized commands, and the time to make the grammar and load the recogniser.
errand_benchmark(voice SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/listen_bench.cpp DEPENDS errand::voice)
