# SPDX-License-Identifier: GPL-3.0-or-later
# OSMesa software renderer: headless pictures of a WorldSnapshot. OSMesa is
# linked privately by loco_core (core/CMakeLists.txt); modulecolors is also
# what the grid view colours modules with, without the renderer. The clip
# encoder pipes frames into Debian's ffmpeg (QProcess, QtCore only).
target_sources(loco_core PRIVATE
  modulecolors.h modulecolors.cpp
  boxgeometry.h boxgeometry.cpp
  camera.h camera.cpp
  clipencoder.h clipencoder.cpp
  offscreenrenderer.h offscreenrenderer.cpp
)
