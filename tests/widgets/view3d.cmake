# SPDX-License-Identifier: GPL-3.0-or-later
# The live 3D view (widgets/view3d): real simulation and OSMesa rendering on
# the offscreen platform.
add_executable(test_simview ${CMAKE_CURRENT_LIST_DIR}/test_simview.cpp)
target_link_libraries(test_simview PRIVATE loco_widgets Qt6::Test)
target_compile_definitions(test_simview PRIVATE LOCO_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_test(NAME gui.simview COMMAND test_simview)
set_tests_properties(gui.simview PROPERTIES ENVIRONMENT "${_gui_env}" TIMEOUT 180)
