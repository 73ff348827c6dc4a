# Tests of choros-cli: most run the real executable (see cli_runner.h); cli_settings_test.cpp
# parses the options generated from the settings table in process.
file(GLOB cli_test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
choros_add_test(test_cli SOURCES ${cli_test_sources} cli_runner.cpp
  DEPS choros_base choros_motion choros_io choros_sample choros_analysis choros_graph choros_synthesis
       choros_tempo choros_project choros_cli nlohmann_json::nlohmann_json
  LABEL cli)
add_dependencies(test_cli choros-cli)
