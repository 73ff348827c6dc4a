# choros_ui: every Qt widget, model, command and worker of the editor. app/main.cpp is a thin shell.
# Sources are globbed so that new views (timeline, graph, plots, inspector) are picked up on their own.
file(GLOB_RECURSE ui_sources CONFIGURE_DEPENDS
  ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/*.h)
# While many people edit ui/ at once, a developer may leave someone's half-written folder out of
# their own build dir, e.g. -DCHOROS_UI_EXCLUDE_REGEX=/ui/dialogs/ (empty = build everything).
set(CHOROS_UI_EXCLUDE_REGEX "" CACHE STRING "Regex of ui/ sources to leave out (local builds only)")
if(CHOROS_UI_EXCLUDE_REGEX)
  list(FILTER ui_sources EXCLUDE REGEX "${CHOROS_UI_EXCLUDE_REGEX}")
endif()
add_library(choros_ui STATIC ${ui_sources} ${PROJECT_SOURCE_DIR}/resources/resources.qrc)
add_library(choros::ui ALIAS choros_ui)
# moc and rcc only where Qt's meta-objects and resources live (not on core, tests or tools).
set_target_properties(choros_ui PROPERTIES AUTOMOC ON AUTORCC ON)
target_include_directories(choros_ui PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(choros_ui
  PUBLIC Qt6::Core Qt6::Gui Qt6::Widgets Qt6::OpenGL Qt6::OpenGLWidgets Qt6::Charts Qt6::Multimedia
         choros::base choros::motion
  PRIVATE choros_warnings)
# Optional core modules: each one that exists is linked and announced as CHOROS_HAVE_<MODULE>, so the
# editor builds (with reduced features) while the team is still writing them.
foreach(module io sample analysis graph synthesis tempo project retarget)
  if(TARGET choros_${module})
    string(TOUPPER ${module} module_upper)
    target_link_libraries(choros_ui PUBLIC choros_${module})
    target_compile_definitions(choros_ui PUBLIC CHOROS_HAVE_${module_upper}=1)
  endif()
endforeach()
# Greek translation: translations/choros_el.ts (lupdate over ui/ and app/, filled in by hand) is
# compiled by lrelease and embedded as :/i18n/choros_el.qm (ui/controllers/language.h loads it).
qt_add_translations(choros_ui TS_FILES ${PROJECT_SOURCE_DIR}/translations/choros_el.ts
                    RESOURCE_PREFIX /i18n LRELEASE_OPTIONS -silent)
