# SPDX-License-Identifier: GPL-3.0-or-later
# Gait files: JSON round trip, located errors, the robot check.
add_executable(test_gait test_gait.cpp ../support/simtestsupport.h)
target_link_libraries(test_gait PRIVATE loco_core GTest::gtest_main GTest::gmock)
target_compile_definitions(test_gait PRIVATE LOCO_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(test_gait TEST_PREFIX "gait." DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300)

# Gait library files (docs/gait-library.md): round trip and located errors.
add_executable(test_gaitlibrary test_gaitlibrary.cpp ../support/simtestsupport.h)
target_link_libraries(test_gaitlibrary PRIVATE loco_core GTest::gtest_main GTest::gmock)
target_compile_definitions(test_gaitlibrary PRIVATE LOCO_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(test_gaitlibrary TEST_PREFIX "gait." DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300)
