# SPDX-License-Identifier: BSD-3-Clause
# sinew_web: bundles web/src/*.js (uPlot, three.js) with esbuild into share/sinew/web/ of the build
# tree (report.bundle.js and replay.bundle.js), where sinew_report finds them as in an install.
# Needs node and `npm ci` in web/ first (scripts/web.sh does it). Without node the target only says so,
# and writing a page fails with an error naming the missing bundle.
set(SINEW_WEB_BUNDLE_DIR ${CMAKE_BINARY_DIR}/share/sinew/web CACHE INTERNAL "Where sinew_web writes the page bundles")
find_program(SINEW_NODE node)
find_program(SINEW_NPM npm)
if(NOT SINEW_NODE OR NOT SINEW_NPM)
  message(STATUS "sinew_web: node or npm not found: the report and replay pages cannot be written")
  add_custom_target(sinew_web COMMAND ${CMAKE_COMMAND} -E echo
    "sinew_web: skipped, node or npm not found (install nodejs and npm: scripts/bootstrap.sh)")
  return()
endif()
file(GLOB SINEW_WEB_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.js)
add_custom_command(
  OUTPUT ${SINEW_WEB_BUNDLE_DIR}/report.bundle.js ${SINEW_WEB_BUNDLE_DIR}/replay.bundle.js
  COMMAND ${SINEW_NODE} ${CMAKE_CURRENT_SOURCE_DIR}/build.mjs ${SINEW_WEB_BUNDLE_DIR}
  DEPENDS ${SINEW_WEB_SOURCES} ${CMAKE_CURRENT_SOURCE_DIR}/build.mjs ${CMAKE_CURRENT_SOURCE_DIR}/package-lock.json
  WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}
  COMMENT "sinew_web: bundling the report and replay pages (esbuild)"
  VERBATIM)
add_custom_target(sinew_web DEPENDS ${SINEW_WEB_BUNDLE_DIR}/report.bundle.js ${SINEW_WEB_BUNDLE_DIR}/replay.bundle.js)
install(FILES ${SINEW_WEB_BUNDLE_DIR}/report.bundle.js ${SINEW_WEB_BUNDLE_DIR}/replay.bundle.js
        DESTINATION ${CMAKE_INSTALL_DATADIR}/sinew/web OPTIONAL)
