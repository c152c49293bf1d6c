# SPDX-License-Identifier: GPL-3.0-or-later
# The studio's window lives in a library so the GUI tests drive the same code.
add_library(locostudio_ui STATIC
  mainwindow.h mainwindow.cpp
  documentfiles.h documentfiles.cpp
  documentexports.h documentexports.cpp
  recoverystore.h recoverystore.cpp
  recentfiles.h recentfiles.cpp
  languageswitcher.h languageswitcher.cpp
  userguide.h userguide.cpp
)
target_include_directories(locostudio_ui PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
# The data directory as seen from the installed binary (cmake/LocoInstall.cmake).
include(GNUInstallDirs)
file(RELATIVE_PATH _loco_installed_data /${CMAKE_INSTALL_BINDIR} /${CMAKE_INSTALL_DATADIR}/locostudio)
target_compile_definitions(locostudio_ui PRIVATE LOCO_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                           LOCO_INSTALLED_DATA="${_loco_installed_data}")
target_link_libraries(locostudio_ui PUBLIC loco_widgets Qt6::Widgets Qt6::Svg)

qt_add_resources(locostudio_ui "studio_icons"
  PREFIX "/icons"
  BASE "${PROJECT_SOURCE_DIR}/resources/icons"
  FILES "${PROJECT_SOURCE_DIR}/resources/icons/locostudio.svg")
# The user guide (F1), in each language, from docs/guide/.
qt_add_resources(locostudio_ui "studio_help"
  PREFIX "/help"
  BASE "${PROJECT_SOURCE_DIR}/docs/guide"
  FILES "${PROJECT_SOURCE_DIR}/docs/guide/user-guide.en.md" "${PROJECT_SOURCE_DIR}/docs/guide/user-guide.cs.md")

# Czech is complete; lupdate scans core, widgets and the studio. The .qm files
# are embedded under :/i18n.
qt_add_translations(locostudio_ui
  TS_FILES "${PROJECT_SOURCE_DIR}/translations/locostudio_cs.ts"
  SOURCES ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/widgets ${PROJECT_SOURCE_DIR}/core
  LUPDATE_OPTIONS -no-obsolete -locations none)
# English is the source language and needs only its plural forms ("1 module",
# "2 modules" for "%n module(s)"): translations/locostudio_en.ts holds just
# those (lupdate -pluralonly, docs/building.md), embedded beside Czech.
add_custom_target(locostudio_plurals)
qt_add_lrelease(locostudio_plurals
  TS_FILES "${PROJECT_SOURCE_DIR}/translations/locostudio_en.ts"
  QM_FILES_OUTPUT_VARIABLE _loco_plural_qm
  NO_TARGET_DEPENDENCY NO_GLOBAL_TARGET)
qt_add_resources(locostudio_ui "studio_plurals"
  PREFIX "/i18n"
  BASE "${CMAKE_CURRENT_BINARY_DIR}"
  FILES ${_loco_plural_qm})

add_executable(locostudio main.cpp
  performanceprobe.h performanceprobe.cpp
  studioapplication.h studioapplication.cpp)
target_link_libraries(locostudio PRIVATE locostudio_ui)
