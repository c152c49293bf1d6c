# SPDX-License-Identifier: GPL-3.0-or-later
# Installing LocoStudio like real software (docs/packaging.md): the three
# programs, the robot library, the experiment specs, the translations and
# the docs in the GNUInstallDirs places; desktop entry, icons, MIME types,
# AppStream metadata, man pages from the programs' own help, bash
# completion; and a .deb through CPack whose library dependencies
# dpkg-shlibdeps computes.
include(GNUInstallDirs)

set(LOCO_APP_ID "org.locostudio.LocoStudio")
set(LOCO_HOMEPAGE_URL "https://locostudio.org" CACHE STRING "Home page named in the AppStream metadata and the package")
set(LOCO_RELEASE_DATE "2026-12-20" CACHE STRING "Date of this version's release (AppStream)")
# Where the programs look for the robots and specs when installed: relative
# to the binary, so a package and a `cmake --install --prefix` both work.
set(LOCO_DATA_SUBDIR "${CMAKE_INSTALL_DATADIR}/locostudio")
# Debian names the doc directory after the package, not the CMake project.
set(LOCO_DOC_DIR "${CMAKE_INSTALL_DATADIR}/doc/locostudio")

install(TARGETS loco locostudio loco-robotd RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY ${PROJECT_SOURCE_DIR}/robots/ DESTINATION ${LOCO_DATA_SUBDIR}/robots FILES_MATCHING PATTERN "*.grid"
        PATTERN profiles EXCLUDE)
# loco-robotd --profile's examples (docs/robot-profile.md).
install(DIRECTORY ${PROJECT_SOURCE_DIR}/robots/profiles/ DESTINATION ${LOCO_DATA_SUBDIR}/robots/profiles
        FILES_MATCHING PATTERN "*.json")
install(DIRECTORY ${PROJECT_SOURCE_DIR}/experiments/ DESTINATION ${LOCO_DATA_SUBDIR}/experiments
        FILES_MATCHING PATTERN "*.json" PATTERN "*.md")
install(FILES ${PROJECT_SOURCE_DIR}/README.md DESTINATION ${LOCO_DOC_DIR})
# Debian's machine-readable copyright file, where every package keeps it.
install(FILES ${PROJECT_SOURCE_DIR}/packaging/copyright DESTINATION ${LOCO_DOC_DIR})
install(DIRECTORY ${PROJECT_SOURCE_DIR}/docs/ DESTINATION ${LOCO_DOC_DIR}
        FILES_MATCHING PATTERN "*.md" PATTERN "*.png")

# Desktop integration.
install(FILES ${PROJECT_SOURCE_DIR}/packaging/${LOCO_APP_ID}.desktop DESTINATION ${CMAKE_INSTALL_DATADIR}/applications)
install(FILES ${PROJECT_SOURCE_DIR}/packaging/${LOCO_APP_ID}.mime.xml DESTINATION ${CMAKE_INSTALL_DATADIR}/mime/packages
        RENAME ${LOCO_APP_ID}.xml)
configure_file(${PROJECT_SOURCE_DIR}/packaging/${LOCO_APP_ID}.metainfo.xml.in
               ${PROJECT_BINARY_DIR}/packaging/${LOCO_APP_ID}.metainfo.xml @ONLY)
install(FILES ${PROJECT_BINARY_DIR}/packaging/${LOCO_APP_ID}.metainfo.xml DESTINATION ${CMAKE_INSTALL_DATADIR}/metainfo)
install(FILES ${PROJECT_SOURCE_DIR}/packaging/loco.bash-completion DESTINATION ${CMAKE_INSTALL_DATADIR}/bash-completion/completions
        RENAME loco)

# Programs run at build time: in a sanitizer build, Qt's one-off allocations
# at exit must not fail the build as leaks.
set(_loco_tool_env)
if(LOCO_SANITIZE)
  set(_loco_tool_env ASAN_OPTIONS=detect_leaks=0)
endif()

# The icon: the SVG, and PNGs drawn from it at build time.
set(_loco_icon_svg ${PROJECT_SOURCE_DIR}/resources/icons/locostudio.svg)
install(FILES ${_loco_icon_svg} DESTINATION ${CMAKE_INSTALL_DATADIR}/icons/hicolor/scalable/apps RENAME ${LOCO_APP_ID}.svg)
set(_loco_icon_pngs)
foreach(size 16 24 32 48 64 128 256)
  set(_png ${PROJECT_BINARY_DIR}/packaging/icons/${size}/${LOCO_APP_ID}.png)
  add_custom_command(OUTPUT ${_png}
    COMMAND ${CMAKE_COMMAND} -E make_directory ${PROJECT_BINARY_DIR}/packaging/icons/${size}
    COMMAND ${CMAKE_COMMAND} -E env QT_QPA_PLATFORM=offscreen ${_loco_tool_env} $<TARGET_FILE:loco-iconrender> ${_loco_icon_svg} ${size} ${_png}
    DEPENDS loco-iconrender ${_loco_icon_svg}
    COMMENT "Icon ${size}×${size}" VERBATIM)
  list(APPEND _loco_icon_pngs ${_png})
  install(FILES ${_png} DESTINATION ${CMAKE_INSTALL_DATADIR}/icons/hicolor/${size}x${size}/apps)
endforeach()
add_custom_target(loco_icons ALL DEPENDS ${_loco_icon_pngs})

# Man pages from each program's --help and --version (help2man), so they
# never drift from the programs.
find_program(LOCO_HELP2MAN help2man)
if(LOCO_HELP2MAN)
  set(_loco_manpages)
  foreach(entry "loco|modular-robot locomotion from the command line"
                "locostudio|modular-robot locomotion studio"
                "loco-robotd|robot emulator speaking the LocoStudio robot protocol")
    string(REPLACE "|" ";" entry "${entry}")
    list(GET entry 0 program)
    list(GET entry 1 summary)
    set(_man ${PROJECT_BINARY_DIR}/packaging/man/${program}.1)
    add_custom_command(OUTPUT ${_man}
      COMMAND ${CMAKE_COMMAND} -E make_directory ${PROJECT_BINARY_DIR}/packaging/man
      COMMAND ${CMAKE_COMMAND} -E env QT_QPA_PLATFORM=offscreen LC_ALL=C.UTF-8 ${_loco_tool_env}
              ${LOCO_HELP2MAN} --no-info --no-discard-stderr --section=1 --name=${summary}
              --include=${PROJECT_SOURCE_DIR}/packaging/man-see-also.h2m --output=${_man} $<TARGET_FILE:${program}>
      DEPENDS ${program} ${PROJECT_SOURCE_DIR}/packaging/man-see-also.h2m
      COMMENT "Man page ${program}(1)" VERBATIM)
    list(APPEND _loco_manpages ${_man})
    install(FILES ${_man} DESTINATION ${CMAKE_INSTALL_MANDIR}/man1)
  endforeach()
  add_custom_target(loco_manpages ALL DEPENDS ${_loco_manpages})
else()
  message(WARNING "help2man not found: no man pages (Debian package help2man)")
endif()

# The Debian package: `cmake --build build/release --target package`.
set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGE_NAME locostudio)
set(CPACK_PACKAGE_VERSION ${PROJECT_VERSION})
set(CPACK_PACKAGE_VENDOR "The LocoStudio developers")
set(CPACK_PACKAGE_CONTACT "The LocoStudio developers <packages@locostudio.org>")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "Modular-robot locomotion studio")
set(CPACK_PACKAGE_DESCRIPTION
    "Design robots of cube modules on a grid, simulate them with ODE, optimize the\n"
    "central pattern generators that drive them (PSO, GA with UNDX, fitness\n"
    "estimation, CMA-ES), train gaits robust to failed modules and push them to\n"
    "the robot. Includes the loco command line and the loco-robotd emulator.")
string(JOIN "" CPACK_PACKAGE_DESCRIPTION ${CPACK_PACKAGE_DESCRIPTION})
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SECTION science)
set(CPACK_DEBIAN_PACKAGE_HOMEPAGE ${LOCO_HOMEPAGE_URL})
# Shared libraries: computed by dpkg-shlibdeps from the binaries.
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
# What no binary links but the programs load or run: Qt's platform plugins
# (the studio's window, offscreen rendering of reports), the Czech Qt
# translations, ffmpeg for clips, a font for the offscreen platform.
set(CPACK_DEBIAN_PACKAGE_DEPENDS "qt6-qpa-plugins, qt6-translations-l10n, fonts-dejavu-core")
set(CPACK_DEBIAN_PACKAGE_RECOMMENDS "ffmpeg")
include(CPack)
