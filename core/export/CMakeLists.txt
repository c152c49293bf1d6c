# Exports of an organism and its gaits to other tools (docs/export.md).
target_sources(loco_core PRIVATE
  exporttext.h exporttext.cpp
  urdfwriter.h urdfwriter.cpp
  cfirmwarewriter.h cfirmwarewriter.cpp
)
