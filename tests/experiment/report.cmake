# SPDX-License-Identifier: GPL-3.0-or-later
# The study report's statistics and analyses (core side).
foreach(unit statistics analysis)
  add_executable(test_report_${unit} ${CMAKE_CURRENT_LIST_DIR}/test_${unit}.cpp)
  target_link_libraries(test_report_${unit} PRIVATE loco_core GTest::gtest_main)
  target_compile_definitions(test_report_${unit} PRIVATE LOCO_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  gtest_discover_tests(test_report_${unit}
    TEST_PREFIX "experiment.${unit}."
    PROPERTIES ENVIRONMENT "LC_ALL=C.UTF-8" LABELS core TIMEOUT 60)
endforeach()
