# OSMesa software renderer: headless pictures of a WorldSnapshot. OSMesa is
# linked privately by loco_core (core/CMakeLists.txt); modulecolors is listed
# there too because the grid view uses it without the renderer. The clip
# encoder pipes frames into Debian's ffmpeg (QProcess, QtCore only).
target_sources(loco_core PRIVATE
  boxgeometry.h boxgeometry.cpp
  camera.h camera.cpp
  clipencoder.h clipencoder.cpp
  offscreenrenderer.h offscreenrenderer.cpp
)
