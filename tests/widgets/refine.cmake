# SPDX-License-Identifier: GPL-3.0-or-later
# Hardware ▸ Refine on robot… against the real loco-robotd (MuJoCo) over loopback TCP.
if(TARGET loco_mujoco)
  add_executable(test_refinedialog test_refinedialog.cpp)
  target_link_libraries(test_refinedialog PRIVATE locostudio_ui Qt6::Test)
  target_compile_definitions(test_refinedialog PRIVATE
    LOCO_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    LOCO_ROBOTD="$<TARGET_FILE:loco-robotd>")
  add_dependencies(test_refinedialog loco-robotd)
  add_test(NAME gui.refinedialog COMMAND test_refinedialog)
  set_tests_properties(gui.refinedialog PROPERTIES ENVIRONMENT "${_gui_env}" TIMEOUT 300)
endif()
