# errand_report: evaluation runs (eval run, parse, listen, gpsr JSON) as one self-contained HTML
# report, and two runs compared. The page's script (web/src/report/, Chart.js) is bundled by
# esbuild from what `npm ci` installed into web/node_modules and compiled into the library, so
# a report carries everything it needs and the build downloads nothing.
set(report_web ${PROJECT_SOURCE_DIR}/web)
if(EXISTS ${report_web}/node_modules/.bin/esbuild AND EXISTS ${report_web}/node_modules/chart.js/package.json)
  find_program(ERRAND_NODE node REQUIRED)
  file(GLOB report_page_inputs CONFIGURE_DEPENDS ${report_web}/src/report/*.ts)
  set(report_page_script ${CMAKE_CURRENT_BINARY_DIR}/report_page_script.cpp)
  add_custom_command(
    OUTPUT ${report_page_script} ${PROJECT_BINARY_DIR}/web/report.js
    COMMAND ${ERRAND_NODE} build-report.mjs ${PROJECT_BINARY_DIR}/web/report.js ${report_page_script}
    WORKING_DIRECTORY ${report_web}
    DEPENDS ${report_page_inputs} ${report_web}/build-report.mjs ${report_web}/package-lock.json
    COMMENT "Bundling the evaluation report page (TypeScript, Chart.js, esbuild)"
    VERBATIM)
else()
  set(report_page_script no_page_script.cpp)
  message(WARNING "errand report: web/node_modules has no esbuild or chart.js, so reports are written without their "
                  "charts; run `npm ci --prefix web` (scripts/setup.sh does) and configure again")
endif()

errand_module(report
  SOURCES read.cpp model.cpp compare.cpp html.cpp ${report_page_script}
  DEPENDS errand::common nlohmann_json::nlohmann_json)
target_include_directories(errand_report PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})

errand_tests(report SOURCES tests/read_test.cpp tests/model_test.cpp tests/compare_test.cpp tests/html_test.cpp
  DEPENDS errand::report)
