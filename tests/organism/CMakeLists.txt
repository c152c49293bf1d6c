# SPDX-License-Identifier: GPL-3.0-or-later
# TEST_PREFIX puts the unit name into every ctest name, so `ctest -R grid`
# selects exactly these suites.
foreach(unit gridparser gridvalidation gridroundtrip)
  add_executable(test_${unit} test_${unit}.cpp)
  target_link_libraries(test_${unit} PRIVATE loco_core GTest::gtest_main)
  target_compile_definitions(test_${unit} PRIVATE LOCO_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  gtest_discover_tests(test_${unit}
    TEST_PREFIX "${unit}."
    PROPERTIES ENVIRONMENT "LC_ALL=C.UTF-8" LABELS core TIMEOUT 60)
endforeach()
