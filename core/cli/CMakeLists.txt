# Every cmd_*.cpp is one subcommand; they self-register, so choros-cli links this whole-archive.
file(GLOB cli_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
set(cli_deps choros::base CLI11::CLI11 nlohmann_json::nlohmann_json)
foreach(module motion io sample analysis graph synthesis tempo project)
  if(TARGET choros_${module})
    list(APPEND cli_deps choros_${module})
  endif()
endforeach()
choros_add_core_module(cli SOURCES ${cli_sources} DEPS ${cli_deps})
