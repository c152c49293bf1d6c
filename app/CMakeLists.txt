# SPDX-License-Identifier: GPL-3.0-or-later
add_subdirectory(cli)
add_subdirectory(studio)
add_subdirectory(robotd)
add_subdirectory(iconrender)
