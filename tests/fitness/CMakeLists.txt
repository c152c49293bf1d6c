# SPDX-License-Identifier: GPL-3.0-or-later
# Fitness tasks (Eq. 4.1).
add_executable(test_fitness test_fitness.cpp ../support/simtestsupport.h)
target_link_libraries(test_fitness PRIVATE loco_core GTest::gtest_main)
target_compile_definitions(test_fitness PRIVATE LOCO_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(test_fitness TEST_PREFIX "fitness." DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300)
