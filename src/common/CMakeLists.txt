errand_module(common
  SOURCES error.cpp text.cpp atomic_file.cpp data_dir.cpp progress.cpp diagnostics.cpp corpus.cpp
  DEPENDS fmt::fmt spdlog::spdlog yaml-cpp nlohmann_json::nlohmann_json Boost::boost)
target_compile_definitions(errand_common PRIVATE ERRAND_BUILT_DATA_DIR="${ERRAND_SOURCE_DATA_DIR}")

errand_tests(common
  SOURCES tests/text_test.cpp tests/atomic_file_test.cpp tests/utf8_test.cpp tests/progress_test.cpp tests/yaml_text_test.cpp
          tests/diagnostics_test.cpp tests/corpus_test.cpp tests/edit_distance_test.cpp
  DEPENDS errand::common)
