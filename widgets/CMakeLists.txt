add_library(loco_widgets STATIC
  modulepalette.h modulepalette.cpp
  studiodocument.h studiodocument.cpp
  project/projectfile.h project/projectfile.cpp
)
target_include_directories(loco_widgets PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(loco_widgets
  PUBLIC loco_core Qt6::Widgets Qt6::PrintSupport Qt6::Svg QCustomPlotQt6::QCustomPlotQt6)
# Each panel folder lists its own sources.
include(${CMAKE_CURRENT_LIST_DIR}/editor/editor.cmake OPTIONAL)
include(${CMAKE_CURRENT_LIST_DIR}/view3d/view3d.cmake OPTIONAL)
include(${CMAKE_CURRENT_LIST_DIR}/optimizer/optimizer.cmake OPTIONAL)
include(${CMAKE_CURRENT_LIST_DIR}/failures/failures.cmake OPTIONAL)
include(${CMAKE_CURRENT_LIST_DIR}/hardware/hardware.cmake OPTIONAL)
include(${CMAKE_CURRENT_LIST_DIR}/clip/clip.cmake OPTIONAL)
include(${CMAKE_CURRENT_LIST_DIR}/report/report.cmake OPTIONAL)
