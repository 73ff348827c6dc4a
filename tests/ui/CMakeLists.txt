# test_ui: widget tests of the editor. Each *_test.cpp in this folder joins the one executable; the
# main() in test_main.cpp creates the QApplication. Without a DISPLAY the tests (and their discovery)
# run inside xvfb-run, so the viewport gets a real (Mesa llvmpipe) OpenGL context.
set(ui_test_sources
  boundary_drag_test.cpp
  character_view_test.cpp
  clip_loading_test.cpp
  default_layout_test.cpp
  editor_live_test.cpp
  export_controller_test.cpp
  graph_view_test.cpp
  inspector_test.cpp
  joint_map_test.cpp
  language_switch_test.cpp
  language_test.cpp
  main_window_test.cpp
  music_test.cpp
  number_format_test.cpp
  open_routing_test.cpp
  pipeline_worker_test.cpp
  plots_view_test.cpp
  project_controller_test.cpp
  project_loading_test.cpp
  screenshot_test.cpp
  seam_quality_test.cpp
  theme_test.cpp
  timeline_view_test.cpp
  transport_test.cpp
  undo_commands_test.cpp
  viewport_clip_lifetime_test.cpp
  viewport_framing_test.cpp
  viewport_test.cpp
)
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
