# SPDX-License-Identifier: GPL-3.0-or-later
add_executable(test_render test_render.cpp)
target_link_libraries(test_render PRIVATE GTest::gtest_main loco_core)
gtest_discover_tests(test_render
  TEST_PREFIX "render."
  PROPERTIES LABELS render TIMEOUT 120)

# Clip export with the real ffmpeg/ffprobe, also through the real `loco`.
add_executable(test_clipencoder test_clipencoder.cpp)
target_link_libraries(test_clipencoder PRIVATE GTest::gtest_main loco_core)
target_compile_definitions(test_clipencoder PRIVATE
  LOCO_BIN="$<TARGET_FILE:loco>"
  LOCO_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(test_clipencoder loco)
gtest_discover_tests(test_clipencoder
  TEST_PREFIX "render."
  PROPERTIES ENVIRONMENT "LC_ALL=C.UTF-8" LABELS render TIMEOUT 180)
