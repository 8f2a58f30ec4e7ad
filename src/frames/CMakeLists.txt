# errand_frames: the task frames contract (docs/command-frames.md) that the language module
# produces and the planner consumes: the Frame type, its JSON in both directions, and the
# version of the frames schema. Below language and planner, so both depend on it alone.
errand_module(frames SOURCES src/frame_json.cpp DEPENDS errand::common nlohmann_json::nlohmann_json)

file(GLOB frames_test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/tests/*_test.cpp)
if(frames_test_sources)
  errand_tests(frames SOURCES ${frames_test_sources} DEPENDS errand::frames)
  # Tests build frames with designated initializers naming only the fields they need.
  target_compile_options(errand_frames_tests PRIVATE -Wno-missing-field-initializers)
endif()
