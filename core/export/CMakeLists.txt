# SPDX-License-Identifier: GPL-3.0-or-later
# Exports of an organism and its gaits to other tools (docs/export.md).
target_sources(loco_core PRIVATE
  exporttext.h exporttext.cpp
  bodytree.h bodytree.cpp
  organismcomment.h organismcomment.cpp
  urdfwriter.h urdfwriter.cpp
  mjcfwriter.h mjcfwriter.cpp
  cfirmwarewriter.h cfirmwarewriter.cpp
)
