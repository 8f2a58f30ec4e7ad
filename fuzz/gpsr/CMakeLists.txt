# libFuzzer targets of errand generate and eval gpsr: the frames file of the spoken shapes (loaded
# and generated from) and a GPSR corpus (loaded). Any bytes give commands or a clear error.
errand_fuzzer(generate_frames SOURCE ${CMAKE_CURRENT_SOURCE_DIR}/frames_fuzzer.cpp DEPENDS errand::language
  CORPUS ${CMAKE_CURRENT_SOURCE_DIR}/corpus/frames RUNS 20000)
errand_fuzzer(gpsr_corpus SOURCE ${CMAKE_CURRENT_SOURCE_DIR}/gpsr_corpus_fuzzer.cpp DEPENDS errand::gpsr
  CORPUS ${CMAKE_CURRENT_SOURCE_DIR}/corpus/gpsr_corpus RUNS 20000)
