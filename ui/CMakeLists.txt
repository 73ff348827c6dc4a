# choros_ui: every Qt widget, model, command and worker of the editor. app/main.cpp is a thin shell.
set(ui_sources
  commands/boundary_limits.cpp
  commands/boundary_limits.h
  commands/character_commands.cpp
  commands/character_commands.h
  commands/document_commands.cpp
  commands/document_commands.h
  commands/edit_operations.cpp
  commands/edit_operations.h
  controllers/analysis_binding.cpp
  controllers/analysis_binding.h
  controllers/character_controller.cpp
  controllers/character_controller.h
  controllers/character_retargeter.cpp
  controllers/character_retargeter.h
  controllers/edit_controller.cpp
  controllers/edit_controller.h
  controllers/export_controller.cpp
  controllers/export_controller.h
  controllers/fidelity_meter.cpp
  controllers/fidelity_meter.h
  controllers/file_controller.cpp
  controllers/file_controller.h
  controllers/language.cpp
  controllers/language.h
  controllers/music_controller.cpp
  controllers/music_controller.h
  controllers/music_player.cpp
  controllers/music_player.h
  controllers/playback_controller.cpp
  controllers/playback_controller.h
  controllers/project_controller.cpp
  controllers/project_controller.h
  controllers/quality_binding.cpp
  controllers/quality_binding.h
  controllers/recompute_controller.cpp
  controllers/recompute_controller.h
  controllers/transport_binding.cpp
  controllers/transport_binding.h
  controllers/view_controller.cpp
  controllers/view_controller.h
  controllers/viewport_binding.cpp
  controllers/viewport_binding.h
  data/character_dance.h
  data/core_adapters.cpp
  data/core_adapters.h
  data/loaded_character.cpp
  data/loaded_character.h
  data/music_data.cpp
  data/music_data.h
  data/pattern_palette.cpp
  data/pattern_palette.h
  data/quality_adapters.cpp
  data/quality_adapters.h
  data/take.h
  data/view_data.cpp
  data/view_data.h
  dialogs/export_dialog.cpp
  dialogs/export_dialog.h
  dialogs/joint_map_dialog.cpp
  dialogs/joint_map_dialog.h
  document/document.cpp
  document/document.h
  document/project_mapping.cpp
  document/project_mapping.h
  editor_app.cpp
  editor_app.h
  main_window.cpp
  main_window.h
  util/number_format.cpp
  util/number_format.h
  views/channel_plot.cpp
  views/channel_plot.h
  views/character_renderer.cpp
  views/character_renderer.h
  views/energy_plot.cpp
  views/energy_plot.h
  views/graph_view.cpp
  views/graph_view.h
  views/history_panel.cpp
  views/history_panel.h
  views/inspector.cpp
  views/inspector.h
  views/music_track.cpp
  views/music_track.h
  views/plots_view.cpp
  views/plots_view.h
  views/plots_view_style.cpp
  views/plots_view_style.h
  views/quality_panel.cpp
  views/quality_panel.h
  views/spectrum_plot.cpp
  views/spectrum_plot.h
  views/studio_lighting.h
  views/task_status_widget.cpp
  views/task_status_widget.h
  views/timeline_view.cpp
  views/timeline_view.h
  views/transport_bar.cpp
  views/transport_bar.h
  views/transport_icons.cpp
  views/transport_icons.h
  views/viewport.cpp
  views/viewport.h
  views/viewport_camera.cpp
  views/viewport_camera.h
  views/viewport_character.cpp
  views/viewport_renderer.cpp
  views/viewport_renderer.h
  views/viewport_source.h
  workers/background_job.cpp
  workers/background_job.h
  workers/character_loader.cpp
  workers/character_loader.h
  workers/clip_loader.cpp
  workers/clip_loader.h
  workers/music_loader.cpp
  workers/music_loader.h
  workers/pipeline_worker.cpp
  workers/pipeline_worker.h
  workers/project_loader.cpp
  workers/project_loader.h
)
add_library(choros_ui STATIC ${ui_sources} ${PROJECT_SOURCE_DIR}/resources/resources.qrc)
add_library(choros::ui ALIAS choros_ui)
# moc and rcc only where Qt's meta-objects and resources live (not on core, tests or tools).
set_target_properties(choros_ui PROPERTIES AUTOMOC ON AUTORCC ON)
target_include_directories(choros_ui PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(choros_ui
  PUBLIC Qt6::Core Qt6::Gui Qt6::Widgets Qt6::OpenGL Qt6::OpenGLWidgets Qt6::Charts Qt6::Multimedia
         choros::base choros::motion
  PRIVATE choros_warnings)
target_link_libraries(choros_ui PUBLIC choros_io choros_sample choros_analysis choros_graph
  choros_synthesis choros_tempo choros_project choros_retarget)
# Greek translation: translations/choros_el.ts (lupdate over ui/, app/ and the settings table's
# texts in core/project/settings.cpp, filled from translations/greek.py by fill_ts.py) is compiled
# by lrelease and embedded as :/i18n/choros_el.qm (ui/controllers/language.h loads it).
qt_add_translations(choros_ui TS_FILES ${PROJECT_SOURCE_DIR}/translations/choros_el.ts
                    RESOURCE_PREFIX /i18n LRELEASE_OPTIONS -silent)
