# SPDX-License-Identifier: BSD-3-Clause
# web_browser: the report and replay pages in headless Chromium (browser_test.mjs). Skipped (exit 77)
# only when /usr/bin/chromium is absent; fails without node or the bundles (scripts/web.sh builds them).
if(SINEW_NODE)
  add_test(NAME web_browser
    COMMAND ${SINEW_NODE} ${CMAKE_CURRENT_SOURCE_DIR}/browser_test.mjs --sinew $<TARGET_FILE:sinew_cli>
            --web ${PROJECT_SOURCE_DIR}/web --out ${CMAKE_BINARY_DIR}/web-test
            --screenshots ${CMAKE_BINARY_DIR}/web-screenshots)
  add_test(NAME web_browser_demo
    COMMAND ${SINEW_NODE} ${CMAKE_CURRENT_SOURCE_DIR}/browser_test.mjs --sinew $<TARGET_FILE:sinew_cli>
            --web ${PROJECT_SOURCE_DIR}/web --out ${CMAKE_BINARY_DIR}/web-test-demo
            --screenshots ${CMAKE_BINARY_DIR}/web-screenshots/demo --command demo)
  set_tests_properties(web_browser_demo PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 300)
  add_test(NAME web_browser_wbc  # the wbc report's x-y chart (TALOS com-shift, 2 s)
    COMMAND ${SINEW_NODE} ${CMAKE_CURRENT_SOURCE_DIR}/browser_test.mjs --sinew $<TARGET_FILE:sinew_cli>
            --web ${PROJECT_SOURCE_DIR}/web --out ${CMAKE_BINARY_DIR}/web-test-wbc
            --screenshots ${CMAKE_BINARY_DIR}/web-screenshots/wbc --command wbc)
  set_tests_properties(web_browser_wbc PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 300)
  add_test(NAME web_browser_trot  # the quadruped's report and replay (Go2, 3 s)
    COMMAND ${SINEW_NODE} ${CMAKE_CURRENT_SOURCE_DIR}/browser_test.mjs --sinew $<TARGET_FILE:sinew_cli>
            --web ${PROJECT_SOURCE_DIR}/web --out ${CMAKE_BINARY_DIR}/web-test-trot
            --screenshots ${CMAKE_BINARY_DIR}/web-screenshots/trot --command trot)
  set_tests_properties(web_browser_trot PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 300)
else()
  add_test(NAME web_browser COMMAND sh -c "echo 'web_browser: node not found (scripts/bootstrap.sh installs nodejs)'; exit 1")
endif()
set_tests_properties(web_browser PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 300)
