cmake_minimum_required(VERSION 3.25)
project(errand VERSION 0.1.0 LANGUAGES C CXX)

# errand: turn what a person says into tasks a service robot carries out.
# One library per module under src/<module>/; a module depends only on modules below it:
#   common < knowledge < world < arena < frames < language < voice < tasks < transport < transport_dds
#          < sim | planner < simulation < referee < studio < app
# errand_check_module_order() makes the configure step fail when a module links one at its own
# level or above (sim and planner never know each other: they meet through task messages).

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()

option(ERRAND_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(ERRAND_FUZZ "Build libFuzzer targets (needs clang) and run them as tests" OFF)
option(ERRAND_BENCH "Build the Google Benchmark programs under bench/" ON)

add_compile_options(-Wall -Wextra -Werror)
if(ERRAND_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(fmt REQUIRED)
find_package(spdlog REQUIRED)
find_package(Boost 1.74 REQUIRED)
find_package(PNG REQUIRED)
find_package(GTest REQUIRED)
if(ERRAND_BENCH)
  find_package(benchmark REQUIRED)
endif()

# Where errand finds its shipped data (knowledge base, language files, worlds) when it is run
# from the build tree; ERRAND_DATA overrides it at run time.
set(ERRAND_SOURCE_DATA_DIR "${CMAKE_CURRENT_SOURCE_DIR}/data")

enable_testing()
include(GoogleTest)
include(cmake/errand.cmake)

# Modules in dependency order. Each adds its library, its tests and its fuzz targets.
set(ERRAND_MODULE_LEVELS common knowledge world arena frames language voice tasks transport transport_dds
    "sim|planner" simulation referee "report|gpsr" studio)
foreach(module common knowledge world arena frames language voice tasks transport sim planner simulation referee report gpsr studio app)
  add_subdirectory(src/${module})
  # The DDS transport (Cyclone DDS, ROS 2 naming) is its own library beside the in-process one.
  if(module STREQUAL "transport")
    add_subdirectory(src/transport/dds)
  endif()
endforeach()

if(ERRAND_BENCH)
  add_subdirectory(bench)
endif()
add_subdirectory(fuzz)
add_subdirectory(tests)
errand_check_module_order()
