# SPDX-License-Identifier: GPL-3.0-or-later
add_executable(test_optimizer ${CMAKE_CURRENT_LIST_DIR}/test_optimizer.cpp)
target_link_libraries(test_optimizer PRIVATE loco_widgets Qt6::Test)
target_compile_definitions(test_optimizer PRIVATE LOCO_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_test(NAME gui.optimizer COMMAND test_optimizer)
set_tests_properties(gui.optimizer PROPERTIES ENVIRONMENT "${_gui_env}" TIMEOUT 300)

foreach(_t optimizercontinue progressobjectives physicsrangesrow physicscalibration)
  add_executable(test_${_t} ${CMAKE_CURRENT_LIST_DIR}/test_${_t}.cpp)
  target_link_libraries(test_${_t} PRIVATE loco_widgets Qt6::Test)
  target_compile_definitions(test_${_t} PRIVATE LOCO_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  add_test(NAME gui.${_t} COMMAND test_${_t})
  set_tests_properties(gui.${_t} PROPERTIES ENVIRONMENT "${_gui_env}" TIMEOUT 300)
endforeach()
