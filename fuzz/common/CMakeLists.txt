# libFuzzer target of the one corpus reader every JSON-lines corpus goes through
# (errand/common/corpus.hpp): any bytes give lines of the declared shape or a LoadError.
errand_fuzzer(corpus_lines SOURCE ${CMAKE_CURRENT_SOURCE_DIR}/corpus_lines_fuzzer.cpp DEPENDS errand::common
  CORPUS ${CMAKE_CURRENT_SOURCE_DIR}/corpus/corpus_lines RUNS 20000)
