# End-to-end tests of the `errand` command line: every tests/cli/*_test.cpp goes into one
# GoogleTest program that runs the real executable (see tests/cli/run_errand.hpp).
file(GLOB cli_test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/*_test.cpp)
if(cli_test_sources)
  errand_tests(cli SOURCES ${cli_test_sources} DEPENDS errand::common nlohmann_json::nlohmann_json)
  # Some tests read what the executable wrote with errand's own readers (the WAV of --speak-to).
  target_link_libraries(errand_cli_tests PRIVATE errand::voice)
  target_include_directories(errand_cli_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/cli ${CMAKE_CURRENT_SOURCE_DIR}/support)
  target_compile_definitions(errand_cli_tests PRIVATE ERRAND_EXECUTABLE="$<TARGET_FILE:errand>")
  add_dependencies(errand_cli_tests errand)
endif()
