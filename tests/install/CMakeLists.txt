# SPDX-License-Identifier: GPL-3.0-or-later
# The installed layout (cmake/LocoInstall.cmake), staged into a scratch
# prefix: the installed programs find the installed robots, and the desktop
# entry, AppStream metadata, MIME types, man pages and completion are valid.
# The .deb itself is built, installed and removed by .ci/run.
add_test(NAME install.stagedLayoutWorks
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/staged_install.sh ${PROJECT_BINARY_DIR} ${CMAKE_CURRENT_BINARY_DIR}/stage)
set_tests_properties(install.stagedLayoutWorks PROPERTIES
  LABELS install TIMEOUT 300 ENVIRONMENT "LC_ALL=C.UTF-8;QT_QPA_PLATFORM=offscreen")
