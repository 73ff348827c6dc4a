# Core modules, in dependency order. Each folder defines choros_<module> with choros_add_core_module.
# Nothing under core/ may include a Qt header (tests/qt_free_core.cmake checks it).
foreach(module base motion io sample analysis graph synthesis tempo project retarget cli)
  add_subdirectory(${module})
endforeach()
