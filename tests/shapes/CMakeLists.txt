# SPDX-License-Identifier: GPL-3.0-or-later
# The shape search (docs/shapes-search.md): tiny budgets on the real simulator.
add_executable(test_shapesearch test_shapesearch.cpp)
target_link_libraries(test_shapesearch PRIVATE loco_core GTest::gtest_main)
target_compile_definitions(test_shapesearch PRIVATE LOCO_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(test_shapesearch TEST_PREFIX "shapes." DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300)
