# SPDX-License-Identifier: GPL-3.0-or-later
# The study report: figures, tables and report.html from hand-written study
# directories, through the library and through `loco report`.
add_executable(test_report ${CMAKE_CURRENT_LIST_DIR}/test_report.cpp)
target_link_libraries(test_report PRIVATE loco_widgets Qt6::Test)
target_compile_definitions(test_report PRIVATE LOCO_SOURCE_DIR="${PROJECT_SOURCE_DIR}" LOCO_BIN="$<TARGET_FILE:loco>")
add_dependencies(test_report loco)
add_test(NAME gui.report COMMAND test_report)
set_tests_properties(gui.report PROPERTIES ENVIRONMENT "${_gui_env}" TIMEOUT 300)
