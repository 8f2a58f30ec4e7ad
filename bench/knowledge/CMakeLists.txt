errand_benchmark(knowledge
  SOURCES knowledge_bench.cpp
  DEPENDS errand::knowledge)
