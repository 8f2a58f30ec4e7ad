# errand_studio: the web studio's HTTP server and JSON API (cpp-httplib), and the front end it
# serves (web/, TypeScript built with esbuild at build time; see docs/studio.md).
find_package(PkgConfig REQUIRED)
# Debian's cpp-httplib is compiled into libcpp-httplib.so with OpenSSL, zlib and Brotli support:
# its header must be seen with the same CPPHTTPLIB_* definitions, which pkg-config supplies.
pkg_check_modules(CPP_HTTPLIB REQUIRED IMPORTED_TARGET cpp-httplib)

set(studio_sources world_json.cpp static_files.cpp map_image.cpp evaluation_jobs.cpp folder_revisions.cpp studio_server.cpp)
set(studio_dependencies errand::common errand::world errand::knowledge nlohmann_json::nlohmann_json PNG::PNG
    PkgConfig::CPP_HTTPLIB)
# Commands run through errand's parser, planner and simulator, judged by its referee.
list(APPEND studio_sources simulated_commands.cpp)
list(APPEND studio_dependencies errand::frames errand::language errand::tasks errand::transport errand::sim
     errand::planner errand::simulation errand::referee)

errand_module(studio SOURCES ${studio_sources} DEPENDS ${studio_dependencies})

# The front end, built with the toolchain `npm ci` installed into web/node_modules (setup does
# that; nothing is downloaded here). The server finds it through ERRAND_STUDIO_WEB_DIR.
set(studio_web_source ${PROJECT_SOURCE_DIR}/web)
set(studio_web_output ${PROJECT_BINARY_DIR}/web)
file(GLOB_RECURSE studio_web_inputs CONFIGURE_DEPENDS ${studio_web_source}/src/* ${studio_web_source}/public/*)
if(EXISTS ${studio_web_source}/node_modules/.bin/esbuild)
  find_program(ERRAND_NPM npm REQUIRED)
  add_custom_command(
    OUTPUT ${studio_web_output}/studio.js ${studio_web_output}/index.html
    COMMAND ${ERRAND_NPM} run --silent build -- ${studio_web_output}
    WORKING_DIRECTORY ${studio_web_source}
    DEPENDS ${studio_web_inputs} ${studio_web_source}/package.json ${studio_web_source}/build.mjs
            ${studio_web_source}/tsconfig.json
    COMMENT "Building the errand studio front end (TypeScript, esbuild)"
    VERBATIM)
  add_custom_target(errand_studio_web ALL DEPENDS ${studio_web_output}/studio.js ${studio_web_output}/index.html)
  add_dependencies(errand_studio errand_studio_web)
else()
  message(WARNING "errand studio: web/node_modules is missing, so the page is not built; run `npm ci` in web/ "
                  "(scripts/setup.sh does) and configure again")
endif()
target_compile_definitions(errand_studio PUBLIC ERRAND_STUDIO_WEB_DIR="${studio_web_output}")

set(studio_tests tests/world_json_test.cpp tests/static_files_test.cpp tests/map_image_test.cpp tests/api_test.cpp
    tests/simulated_commands_test.cpp)
errand_tests(studio SOURCES ${studio_tests} DEPENDS errand::studio PkgConfig::CPP_HTTPLIB)
