# The command parser must survive any input: any bytes, any length, without crash or hang.
errand_fuzzer(language_parser SOURCE ${CMAKE_CURRENT_SOURCE_DIR}/parser_fuzzer.cpp
  DEPENDS errand::language CORPUS ${CMAKE_CURRENT_SOURCE_DIR}/corpus/parser RUNS 20000)
