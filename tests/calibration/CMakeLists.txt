# SPDX-License-Identifier: GPL-3.0-or-later
foreach(unit calibrationrecording calibrationfit)
  add_executable(test_${unit} test_${unit}.cpp ../support/simtestsupport.h)
  target_link_libraries(test_${unit} PRIVATE loco_core GTest::gtest_main)
  target_compile_definitions(test_${unit} PRIVATE LOCO_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  gtest_discover_tests(test_${unit} TEST_PREFIX "calibration.${unit}." DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
endforeach()

# loco calibrate against the real loco-robotd over loopback TCP.
add_executable(test_calibratecli test_calibratecli.cpp ../hardware/robotdrunner.h)
target_link_libraries(test_calibratecli PRIVATE loco_core Qt6::Network GTest::gtest_main)
target_compile_definitions(test_calibratecli PRIVATE
  LOCO_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  LOCO_BIN="$<TARGET_FILE:loco>"
  LOCO_ROBOTD="$<TARGET_FILE:loco-robotd>")
add_dependencies(test_calibratecli loco loco-robotd)
gtest_discover_tests(test_calibratecli TEST_PREFIX "calibration.cli." DISCOVERY_TIMEOUT 60
  PROPERTIES ENVIRONMENT "LC_ALL=C.UTF-8" LABELS hardware TIMEOUT 600)
