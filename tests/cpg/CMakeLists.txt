# SPDX-License-Identifier: GPL-3.0-or-later
# TEST_PREFIX puts the unit name into every ctest name, so `ctest -R cpg`
# selects exactly this suite.
add_executable(test_cpg test_cpgparameters.cpp test_cpgdynamics.cpp cpgtestsupport.h
  allocationcounter.h allocationcounter.cpp)
target_link_libraries(test_cpg PRIVATE loco_core GTest::gtest_main)
gtest_discover_tests(test_cpg
  TEST_PREFIX "cpg."
  PROPERTIES LABELS core TIMEOUT 60)
