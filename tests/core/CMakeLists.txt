# SPDX-License-Identifier: GPL-3.0-or-later
# Core's own building blocks: Result, the bounded file reader.
add_executable(test_core test_result.cpp test_boundedfile.cpp ../support/fifowriter.h)
target_link_libraries(test_core PRIVATE loco_core GTest::gtest_main)
gtest_discover_tests(test_core TEST_PREFIX "core." PROPERTIES LABELS core TIMEOUT 120)
