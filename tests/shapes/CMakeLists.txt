# SPDX-License-Identifier: GPL-3.0-or-later
# Shape keys, enumeration and mutations (core/shapes, docs/shapes.md).
foreach(unit shapekey shapeenumeration shapemutation)
  add_executable(test_${unit} test_${unit}.cpp shapetestsupport.h)
  target_link_libraries(test_${unit} PRIVATE loco_core GTest::gtest_main)
  gtest_discover_tests(test_${unit}
    TEST_PREFIX "shapes."
    PROPERTIES ENVIRONMENT "LC_ALL=C.UTF-8" LABELS core TIMEOUT 60)
endforeach()

# The shape search (docs/shapes.md): tiny budgets on the real simulator.
add_executable(test_shapesearch test_shapesearch.cpp)
target_link_libraries(test_shapesearch PRIVATE loco_core GTest::gtest_main)
target_compile_definitions(test_shapesearch PRIVATE LOCO_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(test_shapesearch TEST_PREFIX "shapes." DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300)
