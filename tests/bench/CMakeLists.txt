# SPDX-License-Identifier: GPL-3.0-or-later
# Google Benchmark micro-benchmarks of the hot paths; `loco bench sim` gives
# the whole-simulation figures. The suite runs a very short pass only to keep
# them building and running; measure by hand with build/release/bin/bench_core.
add_executable(bench_core bench_core.cpp)
target_link_libraries(bench_core PRIVATE loco_core benchmark::benchmark)
target_compile_definitions(bench_core PRIVATE LOCO_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_test(NAME bench.core.quick COMMAND bench_core --benchmark_min_time=0.01)
set_tests_properties(bench.core.quick PROPERTIES TIMEOUT 300)


# The robot's failure diagnosis on recorded walks (docs/protocol.md,
# "Diagnosis"): a measurement run by hand; the suite runs a short pass.
add_executable(bench_diagnosis bench_diagnosis.cpp)
target_link_libraries(bench_diagnosis PRIVATE loco_core)
if(TARGET loco_mujoco)
  target_link_libraries(bench_diagnosis PRIVATE loco_mujoco)
endif()
target_compile_definitions(bench_diagnosis PRIVATE LOCO_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_test(NAME bench.diagnosis.quick COMMAND bench_diagnosis --minutes 0.5 --robots snake3 --engine ode)
set_tests_properties(bench.diagnosis.quick PROPERTIES TIMEOUT 300)
