# errand_world: the world model (occupancy grid + semantic layers, queries, updates, files).
errand_module(world
  SOURCES
    geometry.cpp entities.cpp occupancy_grid.cpp png_io.cpp semantic_file.cpp
    world.cpp updates.cpp validation.cpp world_folder.cpp room_segmentation.cpp room_categories.cpp
  DEPENDS errand::common errand::knowledge yaml-cpp Boost::boost PNG::PNG)
# Boost 1.74's Geometry includes headers that Boost itself has deprecated.
target_compile_definitions(errand_world PRIVATE BOOST_ALLOW_DEPRECATED_HEADERS)

errand_tests(world
  SOURCES
    tests/geometry_test.cpp
    tests/occupancy_grid_test.cpp
    tests/semantic_file_test.cpp
    tests/queries_test.cpp
    tests/validation_test.cpp
    tests/updates_test.cpp
    tests/world_folder_test.cpp
    tests/room_segmentation_test.cpp
    tests/room_categories_test.cpp
  DEPENDS errand::world)
