# SPDX-License-Identifier: GPL-3.0-or-later
# PSO / FE-PSO and the shared fitness-estimation equations.
add_executable(test_pso test_pso.cpp)
target_link_libraries(test_pso PRIVATE loco_core GTest::gtest_main)
gtest_discover_tests(test_pso
  TEST_PREFIX "optim."
  PROPERTIES LABELS core TIMEOUT 120)

add_executable(test_fitnessestimation test_fitnessestimation.cpp)
target_link_libraries(test_fitnessestimation PRIVATE loco_core GTest::gtest_main)
gtest_discover_tests(test_fitnessestimation
  TEST_PREFIX "optim."
  PROPERTIES LABELS core TIMEOUT 60)
