# The command parser must survive any input: any bytes, any length, without crash or hang.
if(TARGET errand_language)
  errand_fuzzer(language_parser SOURCE ${CMAKE_CURRENT_SOURCE_DIR}/parser_fuzzer.cpp
    DEPENDS errand::language CORPUS ${CMAKE_CURRENT_SOURCE_DIR}/corpus/parser RUNS 20000)
endif()
