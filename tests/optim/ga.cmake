# SPDX-License-Identifier: GPL-3.0-or-later
# GA and UNDX tests; TEST_PREFIX lets `ctest -R optim` select the optimizer suites.
add_executable(test_ga test_ga.cpp)
target_link_libraries(test_ga PRIVATE loco_core GTest::gtest_main)
gtest_discover_tests(test_ga TEST_PREFIX "optim." PROPERTIES LABELS core TIMEOUT 120)

add_executable(test_undx test_undx.cpp)
target_link_libraries(test_undx PRIVATE loco_core GTest::gtest_main)
gtest_discover_tests(test_undx TEST_PREFIX "optim." PROPERTIES LABELS core TIMEOUT 120)
