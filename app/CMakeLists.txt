# Thin executables: all logic lives in core/ (choros_cli) and ui/ (choros_ui).
if(TARGET choros_cli)
  add_executable(choros-cli cli_main.cpp)
  target_link_libraries(choros-cli PRIVATE "$<LINK_LIBRARY:WHOLE_ARCHIVE,choros_cli>" choros_warnings)
endif()
if(TARGET choros_ui)
  add_executable(choros main.cpp)
  target_link_libraries(choros PRIVATE choros_ui choros_warnings)
endif()
