# SPDX-License-Identifier: GPL-3.0-or-later
# The studio document and everything that is document state: its undo
# commands, the project file, the grid draft, the optimizer settings and the
# one answer to "what is played". It links core and QtGui (QUndoStack) and
# never QtWidgets, so a headless tool could load, edit and save a project.
add_library(loco_document STATIC
  studiodocument.h studiodocument.cpp
  namedgait.h
  gaitresults.h gaitresults.cpp
  playedscene.h
  optimizersettings.h optimizersettings.cpp
  physicscalibration.h physicscalibration.cpp
  describedcommand.h
  setcellscommand.h setcellscommand.cpp
  modulenumbering.h modulenumbering.cpp
  setfailurescommand.h setfailurescommand.cpp
  setsettingscommand.h setsettingscommand.cpp
  gaitcommands.h gaitcommands.cpp
  setrobotresultcommand.h setrobotresultcommand.cpp
  setlibrarycommand.h setlibrarycommand.cpp
  shaperun.h shaperun.cpp
  setshaperuncommand.h setshaperuncommand.cpp
  shapedocument.h shapedocument.cpp
  updateruncommand.h updateruncommand.cpp
  runobjective.h runobjective.cpp
  projectfile.h projectfile.cpp
  griddraft.h griddraft.cpp
  wavegait.h wavegait.cpp
)
target_include_directories(loco_document PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(loco_document PUBLIC loco_core Qt6::Gui)

# The build refuses a QtWidgets dependency: none in what the library links
# (followed through every linked target) and no QtWidgets header among its
# sources (Qt's include root would let <QtWidgets/...> compile).
function(loco_refuse_widgets target)
  set(_seen "")
  set(_queue ${target})
  while(_queue)
    list(POP_FRONT _queue _t)
    if(_t IN_LIST _seen OR NOT TARGET ${_t})
      continue()
    endif()
    list(APPEND _seen ${_t})
    get_target_property(_aliased ${_t} ALIASED_TARGET)
    if(_aliased)
      list(APPEND _queue ${_aliased})
    endif()
    foreach(_property LINK_LIBRARIES INTERFACE_LINK_LIBRARIES)
      get_target_property(_libs ${_t} ${_property})
      if(_libs)
        foreach(_lib IN LISTS _libs)
          string(REGEX REPLACE "^\\$<LINK_ONLY:(.*)>$" "\\1" _lib "${_lib}")
          if(_lib MATCHES "Qt6?::Widgets|Qt6?::PrintSupport|QCustomPlot")
            message(FATAL_ERROR "${target} must not link ${_lib} (reached through ${_t}): the document layer stays free of QtWidgets")
          endif()
          list(APPEND _queue ${_lib})
        endforeach()
      endif()
    endforeach()
  endwhile()
  get_target_property(_sources ${target} SOURCES)
  get_target_property(_dir ${target} SOURCE_DIR)
  foreach(_source IN LISTS _sources)
    file(STRINGS ${_dir}/${_source} _hits REGEX "#[ \t]*include[ \t]*[<\"](QtWidgets/|QWidget|QApplication|QDialog|QMessageBox|QFileDialog)")
    if(_hits)
      message(FATAL_ERROR "${target}: ${_source} includes QtWidgets (${_hits})")
    endif()
  endforeach()
endfunction()
# Once every target exists, so a library defined later is followed too.
cmake_language(DEFER DIRECTORY ${PROJECT_SOURCE_DIR} CALL loco_refuse_widgets loco_document)
