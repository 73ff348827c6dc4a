# Tests of choros-cli: most run the real executable (see cli_runner.h); cli_settings_test.cpp
# parses the options generated from the settings table in process.
set(cli_test_sources
  cli_convert_test.cpp
  cli_hostile_names_test.cpp
  cli_info_test.cpp
  cli_limits_test.cpp
  cli_outputs_test.cpp
  cli_project_test.cpp
  cli_retarget_test.cpp
  cli_sample_test.cpp
  cli_segment_test.cpp
  cli_settings_test.cpp
  cli_synth_character_test.cpp
  cli_synth_test.cpp
  cli_tempo_test.cpp
  golden_corpus_test.cpp
)
choros_add_test(test_cli SOURCES ${cli_test_sources} cli_runner.cpp
  DEPS choros_base choros_motion choros_io choros_sample choros_analysis choros_graph choros_synthesis
       choros_tempo choros_project choros_retarget choros_cli nlohmann_json::nlohmann_json
  LABEL cli)
add_dependencies(test_cli choros-cli)
# Click tracks with known beats for the tempo tests (tests/tempo/click_track.h).
target_link_libraries(test_cli PRIVATE choros_test_click_track)
