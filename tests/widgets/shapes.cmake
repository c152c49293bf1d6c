# SPDX-License-Identifier: GPL-3.0-or-later
# Organism dock ▸ Suggest shapes…: a real search on a tiny budget fills the
# gallery, the run is document state (undo, save, load), double-click opens
# a shape with its gait in a new studio window.
add_executable(test_suggestshapes test_suggestshapes.cpp)
target_link_libraries(test_suggestshapes PRIVATE locostudio_ui Qt6::Test)
target_compile_definitions(test_suggestshapes PRIVATE LOCO_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_test(NAME gui.suggestshapes COMMAND test_suggestshapes)
set_tests_properties(gui.suggestshapes PROPERTIES ENVIRONMENT "${_gui_env}" TIMEOUT 600)
