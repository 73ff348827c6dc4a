# Test programs, one per core module plus the CLI, interop and (with the editor) GUI tests.
# `quick_tests` builds the ones labelled core and cli (see choros_add_test): `./test.sh --quick`.
add_custom_target(quick_tests)
foreach(module base motion io sample analysis graph synthesis tempo project retarget cli interop)
  add_subdirectory(${module})
endforeach()
if(CHOROS_BUILD_UI)
  add_subdirectory(ui)
endif()

add_test(NAME Layering.CoreIsQtFree
  COMMAND ${CMAKE_COMMAND} -DCORE_DIR=${PROJECT_SOURCE_DIR}/core -P ${CMAKE_CURRENT_SOURCE_DIR}/qt_free_core.cmake)
set_tests_properties(Layering.CoreIsQtFree PROPERTIES LABELS core)

add_test(NAME Layering.EverySourceIsListed
  COMMAND ${CMAKE_COMMAND} -DROOT_DIR=${PROJECT_SOURCE_DIR} -P ${CMAKE_CURRENT_SOURCE_DIR}/source_lists.cmake)
set_tests_properties(Layering.EverySourceIsListed PROPERTIES LABELS core)

add_test(NAME Layering.UiFoldersFormAOneWayGraph
  COMMAND ${CMAKE_COMMAND} -DUI_DIR=${PROJECT_SOURCE_DIR}/ui -P ${CMAKE_CURRENT_SOURCE_DIR}/ui_folder_graph.cmake)
set_tests_properties(Layering.UiFoldersFormAOneWayGraph PROPERTIES LABELS core)

add_test(NAME Style.ClangFormat
  COMMAND ${CMAKE_COMMAND} -DROOT_DIR=${PROJECT_SOURCE_DIR} -P ${CMAKE_CURRENT_SOURCE_DIR}/clang_format.cmake)
set_tests_properties(Style.ClangFormat PROPERTIES LABELS core)
