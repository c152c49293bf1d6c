# SPDX-License-Identifier: GPL-3.0-or-later
foreach(unit evaluator failuretraining optimizationrun optimizationrequest startedoptimizer mirrorsharing)
  add_executable(test_${unit} ${CMAKE_CURRENT_LIST_DIR}/test_${unit}.cpp)
  target_link_libraries(test_${unit} PRIVATE loco_core GTest::gtest_main)
  target_compile_definitions(test_${unit} PRIVATE LOCO_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  gtest_discover_tests(test_${unit} TEST_PREFIX "optim." DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
endforeach()
