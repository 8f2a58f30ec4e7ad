# errand_simulation: one command carried out in a fresh simulation, the task planner and the
# simulated robot meeting on an in-process transport under a simulated clock. What `errand run`,
# `errand eval run` and the web studio share; planner and sim still know nothing of each other.
errand_module(simulation SOURCES simulation_run.cpp
  DEPENDS errand::planner errand::sim errand::transport errand::tasks errand::language errand::world errand::knowledge)
