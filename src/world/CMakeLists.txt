# errand_world: the world model (occupancy grid + semantic layers, queries, updates, files).
errand_module(world
  SOURCES
    geometry.cpp entities.cpp occupancy_grid.cpp png_io.cpp semantic_file.cpp
    world.cpp updates.cpp validation.cpp world_folder.cpp
  DEPENDS errand::common errand::knowledge yaml-cpp Boost::boost PNG::PNG)
# Boost 1.74's Geometry includes headers that Boost itself has deprecated.
target_compile_definitions(errand_world PRIVATE BOOST_ALLOW_DEPRECATED_HEADERS)
