# SPDX-License-Identifier: GPL-3.0-or-later
# libFuzzer targets; configure with clang and -DLOCO_FUZZ=ON. Run with a
# scratch directory first so new inputs stay out of the seed corpus:
#   fuzz_gridparser -max_total_time=60 "$(mktemp -d)" tests/fuzz/corpus/gridparser
add_executable(fuzz_gridparser fuzz_gridparser.cpp)
target_link_libraries(fuzz_gridparser PRIVATE loco_core)
target_link_options(fuzz_gridparser PRIVATE -fsanitize=fuzzer)

add_executable(fuzz_gaitfile fuzz_gaitfile.cpp)
target_link_libraries(fuzz_gaitfile PRIVATE loco_core)
target_link_options(fuzz_gaitfile PRIVATE -fsanitize=fuzzer)

add_executable(fuzz_frame fuzz_frame.cpp)
target_link_libraries(fuzz_frame PRIVATE loco_core)
target_link_options(fuzz_frame PRIVATE -fsanitize=fuzzer)

add_executable(fuzz_gaitlibrary fuzz_gaitlibrary.cpp)
target_link_libraries(fuzz_gaitlibrary PRIVATE loco_core)
target_link_options(fuzz_gaitlibrary PRIVATE -fsanitize=fuzzer)
