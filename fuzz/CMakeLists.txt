# libFuzzer targets, one folder per module (fuzz/<module>/CMakeLists.txt with errand_fuzzer),
# seed corpora in fuzz/<module>/corpus/<target>/. Built and run only with -DERRAND_FUZZ=ON (clang).
file(GLOB fuzz_folders CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*/CMakeLists.txt)
foreach(folder_file ${fuzz_folders})
  get_filename_component(folder ${folder_file} DIRECTORY)
  add_subdirectory(${folder})
endforeach()
