# SPDX-License-Identifier: GPL-3.0-or-later
# Clip export (widgets/clip): real simulation, OSMesa and ffmpeg on the
# offscreen platform.
add_executable(test_clipexport ${CMAKE_CURRENT_LIST_DIR}/test_clipexport.cpp)
target_link_libraries(test_clipexport PRIVATE loco_widgets Qt6::Test)
target_compile_definitions(test_clipexport PRIVATE LOCO_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_test(NAME gui.clipexport COMMAND test_clipexport)
set_tests_properties(gui.clipexport PROPERTIES ENVIRONMENT "${_gui_env}" TIMEOUT 300)
