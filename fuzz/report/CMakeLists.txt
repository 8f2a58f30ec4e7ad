# The report's reader of run files: any bytes give a report (and a comparison with itself) that
# says what it could not read; nothing throws, nothing crashes.
errand_fuzzer(report_run_file
  SOURCE ${CMAKE_CURRENT_SOURCE_DIR}/run_file_fuzz.cpp
  DEPENDS errand::report
  CORPUS ${CMAKE_CURRENT_SOURCE_DIR}/corpus/run_file
  RUNS 20000)
