# SPDX-License-Identifier: GPL-3.0-or-later
# GUI tests run on Qt's offscreen platform: no display needed.
set(_gui_env "QT_QPA_PLATFORM=offscreen;LC_ALL=C.UTF-8;QT_LOGGING_RULES=qt.qpa.*=false")

add_executable(test_mainwindow test_mainwindow.cpp)
target_link_libraries(test_mainwindow PRIVATE locostudio_ui Qt6::Test)
target_compile_definitions(test_mainwindow PRIVATE LOCO_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_test(NAME gui.mainwindow COMMAND test_mainwindow)
set_tests_properties(gui.mainwindow PROPERTIES ENVIRONMENT "${_gui_env}" TIMEOUT 120)

add_executable(test_studiotoolbar test_studiotoolbar.cpp)
target_link_libraries(test_studiotoolbar PRIVATE locostudio_ui Qt6::Test)
target_compile_definitions(test_studiotoolbar PRIVATE LOCO_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_test(NAME gui.studiotoolbar COMMAND test_studiotoolbar)
set_tests_properties(gui.studiotoolbar PROPERTIES ENVIRONMENT "${_gui_env}" TIMEOUT 120)

# The real locostudio binary's command line.
add_executable(test_studiocommandline test_studiocommandline.cpp)
target_link_libraries(test_studiocommandline PRIVATE Qt6::Core Qt6::Test)
target_compile_definitions(test_studiocommandline PRIVATE LOCO_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                           LOCOSTUDIO_BIN="$<TARGET_FILE:locostudio>")
add_dependencies(test_studiocommandline locostudio)
add_test(NAME gui.studiocommandline COMMAND test_studiocommandline)
set_tests_properties(gui.studiocommandline PROPERTIES ENVIRONMENT "${_gui_env}" TIMEOUT 300)

add_executable(test_translations test_translations.cpp)
target_link_libraries(test_translations PRIVATE locostudio_ui Qt6::Test)
target_compile_definitions(test_translations PRIVATE
  LOCO_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  LOCO_LUPDATE="$<TARGET_FILE:Qt6::lupdate>")
add_test(NAME gui.translations COMMAND test_translations)
set_tests_properties(gui.translations PROPERTIES ENVIRONMENT "${_gui_env}" TIMEOUT 120)

add_executable(test_userguide test_userguide.cpp)
target_link_libraries(test_userguide PRIVATE locostudio_ui Qt6::Test)
target_compile_definitions(test_userguide PRIVATE LOCO_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_test(NAME gui.userguide COMMAND test_userguide)
set_tests_properties(gui.userguide PROPERTIES ENVIRONMENT "${_gui_env}" TIMEOUT 120)

# The end-to-end test uses a real X server when xvfb-run is there.
add_executable(test_endtoend test_endtoend.cpp)
target_link_libraries(test_endtoend PRIVATE locostudio_ui Qt6::Test)
target_compile_definitions(test_endtoend PRIVATE LOCO_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
find_program(XVFB_RUN xvfb-run)
if(XVFB_RUN)
  add_test(NAME gui.endtoend COMMAND ${XVFB_RUN} -a -s "-screen 0 1400x900x24" $<TARGET_FILE:test_endtoend>)
  set_tests_properties(gui.endtoend PROPERTIES ENVIRONMENT "QT_QPA_PLATFORM=xcb;LC_ALL=C.UTF-8" TIMEOUT 600)
else()
  add_test(NAME gui.endtoend COMMAND test_endtoend)
  set_tests_properties(gui.endtoend PROPERTIES ENVIRONMENT "${_gui_env}" TIMEOUT 600)
endif()

# Each panel's tests; they use _gui_env from above.
include(${CMAKE_CURRENT_LIST_DIR}/editor.cmake)
include(${CMAKE_CURRENT_LIST_DIR}/view3d.cmake)
include(${CMAKE_CURRENT_LIST_DIR}/optimizer.cmake)
include(${CMAKE_CURRENT_LIST_DIR}/failures.cmake)
include(${CMAKE_CURRENT_LIST_DIR}/hardware.cmake)
include(${CMAKE_CURRENT_LIST_DIR}/refine.cmake)
include(${CMAKE_CURRENT_LIST_DIR}/shapes.cmake)
include(${CMAKE_CURRENT_LIST_DIR}/clip.cmake)
include(${CMAKE_CURRENT_LIST_DIR}/report.cmake)
include(${CMAKE_CURRENT_LIST_DIR}/screen.cmake)
