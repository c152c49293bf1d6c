# SPDX-License-Identifier: GPL-3.0-or-later
# The studio on a 1366×768 laptop screen in English and Czech, with the real
# loco-robotd connected (no text cut, no plot's legend or axes out of view),
# and the texts that stayed English in Czech.
add_executable(test_laptopscreen ${CMAKE_CURRENT_LIST_DIR}/test_laptopscreen.cpp ${CMAKE_CURRENT_LIST_DIR}/clippedtexts.h)
target_link_libraries(test_laptopscreen PRIVATE locostudio_ui Qt6::Test)
target_compile_definitions(test_laptopscreen PRIVATE
  LOCO_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  LOCO_ROBOTD="$<TARGET_FILE:loco-robotd>")
add_dependencies(test_laptopscreen loco-robotd)
add_test(NAME gui.laptopscreen COMMAND test_laptopscreen)
set_tests_properties(gui.laptopscreen PROPERTIES ENVIRONMENT "${_gui_env}" TIMEOUT 300)

# What stayed English in a Czech studio: shipped robots' descriptions, the
# Hardware dock's first status, Qt's own What's This? action.
add_executable(test_czech ${CMAKE_CURRENT_LIST_DIR}/test_czech.cpp)
target_link_libraries(test_czech PRIVATE locostudio_ui Qt6::Test)
target_compile_definitions(test_czech PRIVATE LOCO_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_test(NAME gui.czech COMMAND test_czech)
set_tests_properties(gui.czech PROPERTIES ENVIRONMENT "${_gui_env}" TIMEOUT 120)
