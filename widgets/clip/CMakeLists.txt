# SPDX-License-Identifier: GPL-3.0-or-later
# Clip export (View ▸ Export Clip…): a background job that renders a gait
# offscreen into GIF/MP4 through ffmpeg, and its dialog.
target_sources(loco_widgets PRIVATE
  clipexportjob.h clipexportjob.cpp
  clipexportdialog.h clipexportdialog.cpp
)
