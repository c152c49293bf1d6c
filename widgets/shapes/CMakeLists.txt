# SPDX-License-Identifier: GPL-3.0-or-later
# Organism dock ▸ Suggest shapes…: the dialog, its gallery and the
# background job that runs the shape search (docs/shapes-studio.md).
target_sources(loco_widgets PRIVATE
  shapesearchjob.h shapesearchjob.cpp
  shapegallery.h shapegallery.cpp
  suggestshapesdialog.h suggestshapesdialog.cpp
)
