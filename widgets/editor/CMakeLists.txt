# The organism editor: grid editing widget, its brush palette, the shape
# library, undo commands and lenient .grid loading/writing.
target_sources(loco_widgets PRIVATE
  organismeditor.h organismeditor.cpp
  orientationpalette.h orientationpalette.cpp
  shapelibrary.h shapelibrary.cpp
  setcellscommand.h setcellscommand.cpp
  modulepainter.h modulepainter.cpp
  editorpainter.h editorpainter.cpp
  gridlayout.h gridlayout.cpp
  griddraft.h griddraft.cpp
  modulenumbering.h modulenumbering.cpp
)
