# Frames read back from JSON (corpus "expected", stored plans) must survive any input.
errand_fuzzer(frame_json SOURCE ${CMAKE_CURRENT_SOURCE_DIR}/frame_json_fuzzer.cpp
  DEPENDS errand::frames CORPUS ${CMAKE_CURRENT_SOURCE_DIR}/corpus/frame_json RUNS 20000)
