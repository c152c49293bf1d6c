# SPDX-License-Identifier: GPL-3.0-or-later
# The plotting kit every figure shares: QCustomPlot for Qt 6, PNG and SVG
# export, one graph per module. The studio's docks and the study report use it.
add_library(loco_plot STATIC
  qcustomplotheader.h
  plotexport.h plotexport.cpp
  axislabelwrapper.h axislabelwrapper.cpp
  modulegraphs.h
)
target_include_directories(loco_plot PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(loco_plot
  PUBLIC loco::flags Qt6::Widgets Qt6::PrintSupport Qt6::Svg QCustomPlotQt6::QCustomPlotQt6)
