# SPDX-License-Identifier: GPL-3.0-or-later
# The organism editor: grid editing widget, its brush palette and the shape
# library (its undo command and the lenient .grid reading are document/).
target_sources(loco_widgets PRIVATE
  organismeditor.h organismeditor.cpp
  orientationpalette.h orientationpalette.cpp
  shapelibrary.h shapelibrary.cpp
  robotdescriptions.h robotdescriptions.cpp
  modulepainter.h modulepainter.cpp
  editorpainter.h editorpainter.cpp
  editormessages.h editormessages.cpp
  gridlayout.h gridlayout.cpp
)
