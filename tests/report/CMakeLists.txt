# Both report.html pages (tiltwing run and tiltwing batch) opened in headless Chromium over the DevTools
# protocol: no console errors, the video plays, the charts render and answer the mouse, a screenshot of
# each; --self-test also requires broken copies of the page to fail. Skipped (exit 77) without
# chromium or python3-websocket (scripts/install-deps.sh installs both).
if(TILTWING_SANITIZE OR TILTWING_BUILD_FUZZ)
  # as the Python package's tests are: that job is about the C++ code under ASan and UBSan, and the page
  # it would write is the same as this build's
  message(STATUS "tiltwing report browser check: skipped in sanitizer and fuzzer builds")
  return()
endif()
add_test(NAME report_chromium
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_reports_chromium.py $<TARGET_FILE:tiltwing>
          ${CMAKE_CURRENT_BINARY_DIR}/report_chromium --self-test)
set_tests_properties(report_chromium PROPERTIES
  LABELS python
  SKIP_RETURN_CODE 77
  TIMEOUT 90
  ENVIRONMENT "PYTHONDONTWRITEBYTECODE=1")
