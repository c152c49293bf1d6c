# `loco report`: draws with QCustomPlot, so loco links the widgets library
# (main.cpp then creates a QApplication on the offscreen platform).
target_sources(loco PRIVATE
  ${CMAKE_CURRENT_LIST_DIR}/reportcommand.h ${CMAKE_CURRENT_LIST_DIR}/reportcommand.cpp)
target_link_libraries(loco PRIVATE loco_widgets)
