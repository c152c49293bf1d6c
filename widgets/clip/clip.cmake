# Clip export (View ▸ Export Clip…): a background job that renders a gait
# offscreen into GIF/MP4 through ffmpeg, and its dialog.
target_sources(loco_widgets PRIVATE
  clip/clipexportjob.h clip/clipexportjob.cpp
  clip/clipexportdialog.h clip/clipexportdialog.cpp
)
