# Each module's benchmarks live in bench/<module>/ with their own CMakeLists.txt
# (errand_benchmark from cmake/errand.cmake). Figures go into docs/performance.md.
file(GLOB benchmark_folders CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*/CMakeLists.txt)
foreach(folder_file ${benchmark_folders})
  get_filename_component(folder ${folder_file} DIRECTORY)
  add_subdirectory(${folder})
endforeach()
