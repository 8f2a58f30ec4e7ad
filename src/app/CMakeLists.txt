# The `errand` executable. Every file under commands/ registers its own subcommands
# (ERRAND_COMMAND), so the files are compiled straight into the executable: a static library
# would let the linker drop their registrations.
file(GLOB command_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/commands/*.cpp)
add_executable(errand main.cpp command_registry.cpp ${command_sources})
target_include_directories(errand PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
set(app_dependencies errand::common CLI11::CLI11 spdlog::spdlog nlohmann_json::nlohmann_json)
foreach(module knowledge world arena language voice tasks transport transport_dds sim planner simulation referee gpsr studio)
  if(TARGET errand_${module})
    list(APPEND app_dependencies errand::${module})
  endif()
endforeach()
target_link_libraries(errand PRIVATE ${app_dependencies})
set_target_properties(errand PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})

# Command-line tests run the real executable (tests/cli/*.sh or gtest programs that call it).
