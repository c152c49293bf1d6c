# Exports of an organism and its gaits to other tools (docs/export.md).
target_sources(loco_core PRIVATE
  ${CMAKE_CURRENT_LIST_DIR}/exporttext.h ${CMAKE_CURRENT_LIST_DIR}/exporttext.cpp
  ${CMAKE_CURRENT_LIST_DIR}/urdfwriter.h ${CMAKE_CURRENT_LIST_DIR}/urdfwriter.cpp
  ${CMAKE_CURRENT_LIST_DIR}/cfirmwarewriter.h ${CMAKE_CURRENT_LIST_DIR}/cfirmwarewriter.cpp
)
