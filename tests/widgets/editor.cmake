# SPDX-License-Identifier: GPL-3.0-or-later
# The organism editor, driven offscreen with simulated mouse and keys.
add_executable(test_organismeditor ${CMAKE_CURRENT_LIST_DIR}/test_organismeditor.cpp)
target_link_libraries(test_organismeditor PRIVATE loco_widgets Qt6::Test)
target_compile_definitions(test_organismeditor PRIVATE LOCO_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_test(NAME gui.organismeditor COMMAND test_organismeditor)
set_tests_properties(gui.organismeditor PROPERTIES ENVIRONMENT "${_gui_env}" TIMEOUT 120)
