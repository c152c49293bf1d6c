# SPDX-License-Identifier: GPL-3.0-or-later
# Build-time helper: the hicolor PNG icons from the SVG (cmake/LocoInstall.cmake).
add_executable(loco-iconrender main.cpp)
target_link_libraries(loco-iconrender PRIVATE loco::flags Qt6::Gui Qt6::Svg)
