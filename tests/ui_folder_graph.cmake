# The folders of ui/ form a one-way graph. Layers, bottom to top; a folder may include only the
# folders listed for it (and core/, Qt, the standard library):
#
#   util/         formatting helpers (numbers in the UI language's locale)
#   data/         plain data the editor holds and shows: view data for the plots, timeline and
#                 graph (and its conversions from core results), pattern colours, and the loaded
#                 takes, music and character
#   views/        widgets: draw what they are given, report the user's requests as signals; never
#                 the document, commands, workers or controllers (the viewport reads a
#                 ViewportSource it is handed)
#   workers/      background jobs over core functions (threads, progress, cancel), returning data
#   document/     the editor's state (Document) and its mapping to and from a core Project
#   commands/     undoable edits of the document (QUndoCommand)
#   dialogs/      modal dialogs; they may edit the document through commands
#   controllers/  menus and actions, the bindings that keep views in step with the document, the
#                 recompute and the other document-driven jobs
#   ui/*          files directly in ui/ (the main window, the editor application): everything
#
# Fails on an include that leaves this layering (so on any include cycle between folders, which
# needs such an include), on a folder that is not in it, and on a cycle that slipped into the
# lists themselves. Prints the graph on success. Run: cmake -DUI_DIR=<repo>/ui -P <this file>.
cmake_minimum_required(VERSION 3.20)
set(layers util data views workers document commands dialogs controllers ui)
set(allowed_util "")
set(allowed_data util)
set(allowed_views util data)
set(allowed_workers util data)
set(allowed_document util data workers)
set(allowed_commands util data document)
set(allowed_dialogs util data views workers document commands)
set(allowed_controllers util data views workers document commands dialogs)
set(allowed_ui util data views workers document commands dialogs controllers)

if(NOT IS_DIRECTORY "${UI_DIR}")
  message(FATAL_ERROR "UI_DIR='${UI_DIR}' is not a directory")
endif()
# The folder of a path relative to ui/: its first component, or "ui" for a file directly in ui/.
function(folder_of path out)
  string(REGEX MATCH "^[^/]+/" folder "${path}")
  if(folder)
    string(REGEX REPLACE "/$" "" folder "${folder}")
  else()
    set(folder ui)
  endif()
  set(${out} ${folder} PARENT_SCOPE)
endfunction()

file(GLOB_RECURSE sources RELATIVE ${UI_DIR} ${UI_DIR}/*.h ${UI_DIR}/*.cpp)
set(folders "")
set(problems "")
foreach(source ${sources})
  folder_of("${source}" folder)
  list(APPEND folders ${folder})
  if(NOT folder IN_LIST layers)
    string(APPEND problems "  ui/${source}: its folder ui/${folder} is not in the layering of "
                          "tests/ui_folder_graph.cmake (add it there, with what it may include)\n")
  endif()
  file(STRINGS ${UI_DIR}/${source} includes REGEX "^[ \t]*#[ \t]*include[ \t]*\"ui/")
  foreach(line ${includes})
    string(REGEX REPLACE "^[^\"]*\"ui/([^\"]*)\".*$" "\\1" target "${line}")
    folder_of("${target}" target_folder)
    if(NOT target_folder STREQUAL folder)
      list(APPEND edges_${folder} ${target_folder})
      list(APPEND why_${folder}_${target_folder} "${source} -> ui/${target}")
      list(APPEND folders ${target_folder})
      if(folder IN_LIST layers AND NOT target_folder IN_LIST allowed_${folder})
        string(REPLACE ";" ", " may "${allowed_${folder}}")
        if(may STREQUAL "")
          set(may "nothing of ui/")
        endif()
        string(APPEND problems "  ui/${source} includes ui/${target}: ui/${folder} may include "
                               "only ${may}\n")
      endif()
    endif()
  endforeach()
endforeach()
list(REMOVE_DUPLICATES folders)

if(problems)
  message(FATAL_ERROR "ui/ includes break the folder layering (tests/ui_folder_graph.cmake):\n"
                      "${problems}")
endif()

# The allowed lists above are acyclic, so this only guards against editing a cycle into them.
# Depth-first search; state_X is 1 while X is on the stack, 2 once finished.
function(visit folder path)
  set(state_${folder} 1 PARENT_SCOPE)
  set(state_${folder} 1)
  set(edges ${edges_${folder}})
  if(edges)
    list(REMOVE_DUPLICATES edges)
  endif()
  foreach(next ${edges})
    if("${state_${next}}" STREQUAL "1")
      list(GET why_${folder}_${next} 0 example)
      message(FATAL_ERROR "ui/ folders include each other in a cycle: ${path} -> ${next} "
                          "(for instance ${example})")
    elseif(NOT "${state_${next}}" STREQUAL "2")
      visit(${next} "${path} -> ${next}")
      set(state_${next} 2)
      set(state_${next} 2 PARENT_SCOPE)
    endif()
  endforeach()
  set(state_${folder} 2 PARENT_SCOPE)
endfunction()
foreach(folder ${folders})
  if(NOT "${state_${folder}}" STREQUAL "2")
    visit(${folder} ${folder})
  endif()
endforeach()
foreach(folder ${layers})
  set(edges ${edges_${folder}})
  if(edges)
    list(REMOVE_DUPLICATES edges)
    list(SORT edges)
  endif()
  string(REPLACE ";" " " edges "${edges}")
  if(edges STREQUAL "")
    set(edges "(nothing in ui/)")
  endif()
  if(folder STREQUAL "ui")
    message(STATUS "ui/* -> ${edges}")
  else()
    message(STATUS "ui/${folder} -> ${edges}")
  endif()
endforeach()
