# SPDX-License-Identifier: GPL-3.0-or-later
foreach(unit calibrationrecording calibrationfit)
  add_executable(test_${unit} test_${unit}.cpp ../support/simtestsupport.h)
  target_link_libraries(test_${unit} PRIVATE loco_core GTest::gtest_main)
  target_compile_definitions(test_${unit} PRIVATE LOCO_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  gtest_discover_tests(test_${unit} TEST_PREFIX "calibration.${unit}." DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
endforeach()
