# SPDX-License-Identifier: GPL-3.0-or-later
# Failure panel and failure matrix; gait table, parameter editor, signals plot.
foreach(_t test_failurepanel test_gaitsignals test_failureadaptation)
  add_executable(${_t} ${_t}.cpp)
  target_link_libraries(${_t} PRIVATE loco_widgets Qt6::Test)
  target_compile_definitions(${_t} PRIVATE LOCO_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endforeach()
add_test(NAME gui.failurepanel COMMAND test_failurepanel)
add_test(NAME gui.gaitsignals COMMAND test_gaitsignals)
add_test(NAME gui.failureadaptation COMMAND test_failureadaptation)
set_tests_properties(gui.failurepanel gui.gaitsignals gui.failureadaptation PROPERTIES ENVIRONMENT "${_gui_env}" TIMEOUT 300)
# The gait table: its values against core's evaluate(), sorting, CSV.
add_executable(test_gaittable test_gaittable.cpp)
target_link_libraries(test_gaittable PRIVATE loco_widgets Qt6::Test)
target_compile_definitions(test_gaittable PRIVATE LOCO_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_test(NAME gui.gaittable COMMAND test_gaittable)
set_tests_properties(gui.gaittable PROPERTIES ENVIRONMENT "${_gui_env}" TIMEOUT 600)
# The several-gait failure map in the studio at 1366×768, English and Czech.
add_executable(test_failuremaplayout test_failuremaplayout.cpp)
target_link_libraries(test_failuremaplayout PRIVATE locostudio_ui Qt6::Test)
target_compile_definitions(test_failuremaplayout PRIVATE LOCO_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_test(NAME gui.failuremaplayout COMMAND test_failuremaplayout)
set_tests_properties(gui.failuremaplayout PROPERTIES ENVIRONMENT "${_gui_env}" TIMEOUT 600)
