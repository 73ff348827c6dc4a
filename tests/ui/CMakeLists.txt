# test_ui: widget tests of the editor. Each *_test.cpp in this folder joins the one executable; the
# main() in test_main.cpp creates the QApplication. Without a DISPLAY the tests (and their discovery)
# run inside xvfb-run, so the viewport gets a real (Mesa llvmpipe) OpenGL context.
file(GLOB ui_test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
add_executable(test_ui ${ui_test_sources} test_main.cpp test_support.cpp test_support.h)
target_link_libraries(test_ui PRIVATE choros_ui choros_test_click_track Qt6::Test GTest::gtest GTest::gmock choros_warnings)
target_compile_definitions(test_ui PRIVATE
  CHOROS_SHARED_DIR="${CHOROS_SHARED_DIR}" CHOROS_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  CHOROS_BINARY_DIR="${PROJECT_BINARY_DIR}")
set_target_properties(test_ui PROPERTIES
  CROSSCOMPILING_EMULATOR ${CMAKE_CURRENT_SOURCE_DIR}/with_display.sh)
gtest_discover_tests(test_ui DISCOVERY_MODE PRE_TEST DISCOVERY_TIMEOUT 120
  # RUN_SERIAL: GUI tests share one X display under ./test.sh; a window of a test running beside it
  # would take the keyboard focus (window shortcuts only fire in the active window).
  PROPERTIES TIMEOUT 180 RUN_SERIAL TRUE LABELS gui
  ENVIRONMENT "CHOROS_TEST_OUTPUT_DIR=${PROJECT_BINARY_DIR}/ui_screenshots")
add_dependencies(test_ui choros)  # screenshot_test.cpp runs the real executable
