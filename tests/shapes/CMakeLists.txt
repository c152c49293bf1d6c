# SPDX-License-Identifier: GPL-3.0-or-later
# Shape keys, enumeration and mutations (core/shapes, docs/shapes.md).
foreach(unit shapekey shapeenumeration shapemutation)
  add_executable(test_${unit} test_${unit}.cpp shapetestsupport.h)
  target_link_libraries(test_${unit} PRIVATE loco_core GTest::gtest_main)
  gtest_discover_tests(test_${unit}
    TEST_PREFIX "shapes."
    PROPERTIES ENVIRONMENT "LC_ALL=C.UTF-8" LABELS core TIMEOUT 60)
endforeach()
