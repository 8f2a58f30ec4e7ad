# The `errand` executable. Every file under commands/ registers its own subcommands
# (ERRAND_COMMAND), so the files are compiled straight into the executable: a static library
# would let the linker drop their registrations.
file(GLOB command_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/commands/*.cpp)
add_executable(errand main.cpp command_registry.cpp ${command_sources})
target_include_directories(errand PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(errand PRIVATE
  errand::common errand::knowledge errand::world errand::arena errand::language errand::voice errand::tasks
  errand::transport errand::transport_dds errand::sim errand::planner errand::simulation errand::referee errand::report
  errand::gpsr errand::studio CLI11::CLI11 spdlog::spdlog nlohmann_json::nlohmann_json)
set_target_properties(errand PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})

# Command-line tests run the real executable (tests/cli/*.sh or gtest programs that call it).
