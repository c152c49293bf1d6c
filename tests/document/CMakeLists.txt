# SPDX-License-Identifier: GPL-3.0-or-later
# The document layer (widgets/document) without any widget: these tests link
# loco_document and QtTest only, so they do not link if the layer ever uses
# QtWidgets.
foreach(_t test_document test_project test_runresults test_library)
  add_executable(${_t} ${_t}.cpp)
  target_link_libraries(${_t} PRIVATE loco_document Qt6::Test)
  target_compile_definitions(${_t} PRIVATE LOCO_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endforeach()
add_test(NAME document.layer COMMAND test_document)
add_test(NAME document.project COMMAND test_project)
add_test(NAME document.runresults COMMAND test_runresults)
add_test(NAME document.library COMMAND test_library)
set_tests_properties(document.layer document.project document.runresults document.library PROPERTIES ENVIRONMENT "LC_ALL=C.UTF-8" TIMEOUT 120)
