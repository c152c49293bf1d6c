# SPDX-License-Identifier: GPL-3.0-or-later
# Google Benchmark micro-benchmarks of the hot paths; `loco bench sim` gives
# the whole-simulation figures. The suite runs a very short pass only to keep
# them building and running; measure by hand with build/release/bin/bench_core.
add_executable(bench_core bench_core.cpp)
target_link_libraries(bench_core PRIVATE loco_core benchmark::benchmark)
target_compile_definitions(bench_core PRIVATE LOCO_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_test(NAME bench.core.quick COMMAND bench_core --benchmark_min_time=0.01)
set_tests_properties(bench.core.quick PROPERTIES TIMEOUT 300)

