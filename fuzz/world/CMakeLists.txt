# libFuzzer targets of the world module: the map.yaml reader, the semantic.yaml reader (with the
# queries and validation run on whatever it accepts), and the PGM/PNG decoders.
errand_fuzzer(world_map_yaml SOURCE map_yaml_fuzzer.cpp DEPENDS errand::world
  CORPUS ${CMAKE_CURRENT_SOURCE_DIR}/corpus/map_yaml RUNS 20000)
errand_fuzzer(world_semantic SOURCE semantic_fuzzer.cpp DEPENDS errand::world
  CORPUS ${CMAKE_CURRENT_SOURCE_DIR}/corpus/semantic RUNS 20000)
errand_fuzzer(world_image SOURCE image_fuzzer.cpp DEPENDS errand::world
  CORPUS ${CMAKE_CURRENT_SOURCE_DIR}/corpus/image RUNS 20000)
errand_fuzzer(world_segmentation SOURCE segmentation_fuzzer.cpp DEPENDS errand::world
  CORPUS ${CMAKE_CURRENT_SOURCE_DIR}/corpus/segmentation RUNS 20000)
