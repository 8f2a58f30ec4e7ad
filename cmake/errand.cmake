# Helpers shared by every module's CMakeLists.txt.

# errand_module(NAME SOURCES ... DEPENDS ...): the library errand_<NAME> with its public headers
# under src/<NAME>/include/errand/<NAME>/.
function(errand_module name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPENDS" ${ARGN})
  if(ARG_SOURCES)
    add_library(errand_${name} STATIC ${ARG_SOURCES})
    target_include_directories(errand_${name} PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
    target_link_libraries(errand_${name} PUBLIC ${ARG_DEPENDS})
  else()
    add_library(errand_${name} INTERFACE)
    target_include_directories(errand_${name} INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/include)
    target_link_libraries(errand_${name} INTERFACE ${ARG_DEPENDS})
  endif()
  add_library(errand::${name} ALIAS errand_${name})
endfunction()

# errand_tests(NAME SOURCES ... DEPENDS ...): one GoogleTest program per module, every test
# registered with CTest. Tests find shipped data through ERRAND_DATA and the source tree through
# ERRAND_SOURCE_DIR.
function(errand_tests name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPENDS" ${ARGN})
  add_executable(errand_${name}_tests ${ARG_SOURCES})
  target_link_libraries(errand_${name}_tests PRIVATE ${ARG_DEPENDS} GTest::gtest GTest::gtest_main)
  # Test support shared by errand's test programs (tests/support: temporary files removed at exit).
  target_include_directories(errand_${name}_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)
  target_compile_definitions(errand_${name}_tests PRIVATE
    ERRAND_SOURCE_DIR="${PROJECT_SOURCE_DIR}" ERRAND_BINARY_DIR="${PROJECT_BINARY_DIR}")
  gtest_discover_tests(errand_${name}_tests
    PROPERTIES ENVIRONMENT "ERRAND_DATA=${PROJECT_SOURCE_DIR}/data"
    DISCOVERY_TIMEOUT 60)
endfunction()

# errand_fuzzer(NAME SOURCE DEPENDS ... CORPUS dir RUNS n): a libFuzzer target, built only with
# ERRAND_FUZZ (clang), and run by CTest for a bounded number of iterations over its seed corpus.
function(errand_fuzzer name)
  cmake_parse_arguments(ARG "" "SOURCE;CORPUS;RUNS" "DEPENDS" ${ARGN})
  if(NOT ERRAND_FUZZ)
    return()
  endif()
  if(NOT ARG_RUNS)
    set(ARG_RUNS 20000)
  endif()
  add_executable(fuzz_${name} ${ARG_SOURCE})
  target_compile_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
  target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
  target_link_libraries(fuzz_${name} PRIVATE ${ARG_DEPENDS})
  target_compile_definitions(fuzz_${name} PRIVATE ERRAND_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  target_include_directories(fuzz_${name} PRIVATE ${PROJECT_SOURCE_DIR}/fuzz/support)
  set(corpus_args "")
  if(ARG_CORPUS)
    # Copy the seed corpus so libFuzzer's new inputs never land in the source tree.
    set(work_corpus ${CMAKE_CURRENT_BINARY_DIR}/fuzz_${name}_corpus)
    set(corpus_args ${work_corpus})
    add_test(NAME fuzz_${name}
      COMMAND sh -c "rm -rf '${work_corpus}' && mkdir -p '${work_corpus}' && cp -r '${ARG_CORPUS}'/. '${work_corpus}'/ && exec \"$0\" -runs=${ARG_RUNS} -max_len=65536 -timeout=10 '${work_corpus}'" $<TARGET_FILE:fuzz_${name}>)
  else()
    add_test(NAME fuzz_${name} COMMAND fuzz_${name} -runs=${ARG_RUNS} -max_len=65536 -timeout=10)
  endif()
  set_tests_properties(fuzz_${name} PROPERTIES LABELS fuzz ENVIRONMENT "ERRAND_DATA=${PROJECT_SOURCE_DIR}/data")
endfunction()

# errand_benchmark(NAME SOURCES ... DEPENDS ...): a Google Benchmark program under bench/.
function(errand_benchmark name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPENDS" ${ARGN})
  add_executable(bench_${name} ${ARG_SOURCES})
  target_link_libraries(bench_${name} PRIVATE ${ARG_DEPENDS} benchmark::benchmark)
  target_compile_definitions(bench_${name} PRIVATE ERRAND_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endfunction()

# errand_check_module_order(): fails the configure step when a module's library links a module
# at its own level of ERRAND_MODULE_LEVELS or above ("a|b": one level, the two never link each
# other). Tests, benchmarks and the executable may link anything.
function(errand_check_module_order)
  set(level 0)
  foreach(entry ${ERRAND_MODULE_LEVELS})
    string(REPLACE "|" ";" names "${entry}")
    foreach(name ${names})
      set(level_of_${name} ${level})
    endforeach()
    math(EXPR level "${level} + 1")
  endforeach()
  foreach(entry ${ERRAND_MODULE_LEVELS})
    string(REPLACE "|" ";" names "${entry}")
    foreach(module ${names})
      if(NOT TARGET errand_${module})
        message(FATAL_ERROR "errand: module '${module}' of ERRAND_MODULE_LEVELS has no library errand_${module}")
      endif()
      get_target_property(direct errand_${module} LINK_LIBRARIES)
      get_target_property(interface errand_${module} INTERFACE_LINK_LIBRARIES)
      foreach(dependency ${direct} ${interface})
        if(dependency MATCHES "^errand(::|_)(.+)$")
          set(used ${CMAKE_MATCH_2})
          if(DEFINED level_of_${used} AND NOT level_of_${used} LESS level_of_${module})
            message(FATAL_ERROR "errand: module '${module}' links '${used}', which is not below it "
                                "(the order is: ${ERRAND_MODULE_LEVELS})")
          endif()
        endif()
      endforeach()
    endforeach()
  endforeach()
endfunction()

# errand_task_type_parts(PART OUT): the task types that live in a folder of their own
# (src/task_types/<type>/, docs/adding-a-task.md), each with its file PART (planning.cpp in the
# planner, set_up.cpp in the referee, skill.cpp in the simulated robot). The module compiles
# OUT_files and registers every type in OUT_types through errand_task_type_list.
function(errand_task_type_parts part out)
  file(GLOB files CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/src/task_types/*/${part})
  list(SORT files)
  set(types "")
  foreach(file IN LISTS files)
    get_filename_component(folder ${file} DIRECTORY)
    get_filename_component(type ${folder} NAME)
    list(APPEND types ${type})
  endforeach()
  set(${out}_files ${files} PARENT_SCOPE)
  set(${out}_types ${types} PARENT_SCOPE)
endfunction()

# errand_task_type_tests(MODULE OUT): the tests of each task type's part in MODULE, in the type's
# own folder (src/task_types/<type>/tests/MODULE_test.cpp), for the module's test program to
# compile with its own; they may include the module's test helpers (its tests/ folder).
function(errand_task_type_tests module out)
  file(GLOB files CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/src/task_types/*/tests/${module}_test.cpp)
  list(SORT files)
  set(${out} ${files} PARENT_SCOPE)
endfunction()

# errand_task_type_list(TEMPLATE file.in OUTPUT file TYPES ... DECLARE pattern CALL pattern):
# writes the module's registration of those types from its template, in which @declarations@
# becomes DECLARE once per type (each ended by ";") and @calls@ CALL once per type, joined by
# ", "; "@type@" in the patterns is the type's name. The file is rewritten only when it
# changes, so a build redoes nothing for it.
function(errand_task_type_list)
  cmake_parse_arguments(ARG "" "TEMPLATE;OUTPUT;DECLARE;CALL" "TYPES" ${ARGN})
  set(declarations "")
  set(calls "")
  foreach(type IN LISTS ARG_TYPES)
    string(REPLACE "@type@" "${type}" declaration "${ARG_DECLARE}")
    string(REPLACE "@type@" "${type}" call "${ARG_CALL}")
    string(APPEND declarations "${declaration}\;\n")
    if(calls)
      string(APPEND calls ", ")
    endif()
    string(APPEND calls "${call}")
  endforeach()
  string(REPLACE "\\;" ";" declarations "${declarations}")
  configure_file(${ARG_TEMPLATE} ${ARG_OUTPUT} @ONLY)
endfunction()
