# SPDX-License-Identifier: GPL-3.0-or-later
# CMA-ES: unit tests, and the comparison with pagmo2's cmaes (test-only
# dependency; its Boost/Eigen headers come in as system includes).
add_executable(test_cmaes test_cmaes.cpp cmaesbenchmarks.h)
target_link_libraries(test_cmaes PRIVATE loco_core GTest::gtest_main)
gtest_discover_tests(test_cmaes TEST_PREFIX "optim." PROPERTIES LABELS core TIMEOUT 120)

add_executable(test_cmaes_stepsearch test_cmaes_stepsearch.cpp cmaesbenchmarks.h)
target_link_libraries(test_cmaes_stepsearch PRIVATE loco_core GTest::gtest_main)
gtest_discover_tests(test_cmaes_stepsearch TEST_PREFIX "optim." PROPERTIES LABELS core TIMEOUT 120)

find_package(Pagmo REQUIRED)
add_executable(test_cmaes_vs_pagmo test_cmaes_vs_pagmo.cpp cmaesbenchmarks.h)
target_link_libraries(test_cmaes_vs_pagmo PRIVATE loco_core GTest::gtest_main Pagmo::pagmo)
gtest_discover_tests(test_cmaes_vs_pagmo TEST_PREFIX "optim." PROPERTIES LABELS core TIMEOUT 600)
