# Exports (docs/export.md): the URDF is checked by the real check_urdf, the C
# firmware compiled by the real C compiler and compared with core/cpg.
foreach(unit urdf cfirmware exportcli)
  add_executable(test_${unit} test_${unit}.cpp exportsupport.h)
  target_link_libraries(test_${unit} PRIVATE loco_core GTest::gtest_main)
  target_compile_definitions(test_${unit} PRIVATE
    LOCO_BIN="$<TARGET_FILE:loco>"
    LOCO_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  gtest_discover_tests(test_${unit}
    TEST_PREFIX "export."
    PROPERTIES ENVIRONMENT "LC_ALL=C.UTF-8" LABELS export TIMEOUT 120)
endforeach()
add_dependencies(test_exportcli loco)
