# errand_transport_dds: the task messages over Eclipse Cyclone DDS (ROS 2's middleware), with
# ROS 2's topic and type naming. The IDL under idl/ is compiled to C by idlc at build time.
find_package(CycloneDDS REQUIRED)
# The generated C is compiled by the C compiler of the C++ compiler's family, so sanitizer and
# fuzzer builds (clang++) instrument it with the same runtime.
if(NOT CMAKE_C_COMPILER AND CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  get_filename_component(errand_cxx_dir ${CMAKE_CXX_COMPILER} DIRECTORY)
  find_program(errand_clang_c NAMES clang-${CMAKE_CXX_COMPILER_VERSION_MAJOR} clang HINTS ${errand_cxx_dir})
  if(errand_clang_c)
    set(CMAKE_C_COMPILER ${errand_clang_c})
  endif()
endif()
enable_language(C)

set(errand_idl_dir ${PROJECT_SOURCE_DIR}/idl)
file(GLOB_RECURSE errand_idl_files CONFIGURE_DEPENDS ${errand_idl_dir}/*.idl)
# NO_TYPE_INFO: types match by name alone, as they do with rmw_cyclonedds_cpp, so ROS 2 nodes
# built from the same message definitions talk to errand.
idlc_generate(TARGET errand_msgs_idl FILES ${errand_idl_files} BASE_DIR ${errand_idl_dir}
  INCLUDES ${errand_idl_dir} DEFAULT_EXTENSIBILITY final NO_TYPE_INFO)
# The generated C is compiled here, in a library of its own: idlc_generate's interface target
# would hand the .c files to every target that links it, in folders where C is not enabled.
get_target_property(errand_msgs_sources errand_msgs_idl INTERFACE_SOURCES)
add_library(errand_msgs_c STATIC ${errand_msgs_sources})
add_dependencies(errand_msgs_c errand_msgs_idl_generate)
target_include_directories(errand_msgs_c PUBLIC ${CMAKE_CURRENT_BINARY_DIR})
target_link_libraries(errand_msgs_c PUBLIC CycloneDDS::ddsc)

errand_module(transport_dds
  SOURCES entities.cpp wire.cpp dds_transport.cpp command_channel.cpp
  DEPENDS errand::transport errand_msgs_c CycloneDDS::ddsc spdlog::spdlog nlohmann_json::nlohmann_json)

errand_tests(transport_dds
  SOURCES tests/wire_round_trip_test.cpp tests/dds_transport_test.cpp tests/command_channel_test.cpp
  DEPENDS errand::transport_dds)
target_compile_definitions(errand_transport_dds_tests PRIVATE
  ERRAND_DDS_LOOPBACK_CONFIG="${PROJECT_SOURCE_DIR}/config/cyclonedds-loopback.xml")
