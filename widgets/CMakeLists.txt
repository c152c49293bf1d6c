# SPDX-License-Identifier: GPL-3.0-or-later
add_subdirectory(document)
add_library(loco_widgets STATIC
  modulepalette.h modulepalette.cpp
  verticalscrollarea.h verticalscrollarea.cpp
  wheelguard.h wheelguard.cpp
)
target_include_directories(loco_widgets PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(loco_widgets
  PUBLIC loco_core loco_document Qt6::Widgets Qt6::PrintSupport Qt6::Svg QCustomPlotQt6::QCustomPlotQt6)
# The libraries the studio's docks build on, then each dock's folder with its own sources.
add_subdirectory(plot)
add_subdirectory(report)
target_link_libraries(loco_widgets PUBLIC loco_plot loco_report)
add_subdirectory(jobs)
add_subdirectory(editor)
add_subdirectory(view3d)
add_subdirectory(optimizer)
add_subdirectory(failures)
add_subdirectory(gaits)
add_subdirectory(hardware)
add_subdirectory(clip)
add_subdirectory(refine)
add_subdirectory(shapes)
