# The simulator's and the tasks' config loaders (sim.yaml, faults/*.yaml, tasks.yaml): any input
# is a LoadError or a config, never a crash or a hang.
errand_fuzzer(sim_config
  SOURCE sim_config_fuzzer.cpp
  DEPENDS errand::sim errand::tasks
  CORPUS ${CMAKE_CURRENT_SOURCE_DIR}/corpus/sim_config
  RUNS 20000)
