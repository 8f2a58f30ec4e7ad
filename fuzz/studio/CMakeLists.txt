# The studio's decoder of PUT /api/world bodies: any bytes give a SemanticMap or a clear error.
errand_fuzzer(studio_world_json
  SOURCE ${CMAKE_CURRENT_SOURCE_DIR}/world_json_fuzz.cpp
  DEPENDS errand::studio
  CORPUS ${CMAKE_CURRENT_SOURCE_DIR}/corpus/world_json
  RUNS 20000)
