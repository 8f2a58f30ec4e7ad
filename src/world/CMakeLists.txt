# errand_world: the world model (occupancy grid + semantic layers, queries, updates, files).
set(world_sources geometry.cpp entities.cpp occupancy_grid.cpp png_io.cpp semantic_file.cpp)
set(world_dependencies errand::common yaml-cpp Boost::boost PNG::PNG)
if(TARGET errand_knowledge)
  list(APPEND world_dependencies errand::knowledge)
endif()
errand_module(world SOURCES ${world_sources} DEPENDS ${world_dependencies})
target_compile_definitions(errand_world PRIVATE BOOST_ALLOW_DEPRECATED_HEADERS)
