# SPDX-License-Identifier: GPL-3.0-or-later
# The Hardware panel: robot link, push / start / stop / emergency stop, and
# the telemetry plot against the simulation.
target_sources(loco_widgets PRIVATE
  hardwarepanel.h hardwarepanel.cpp hardwarelink.cpp hardwarepairing.cpp hardwareadaptation.cpp
  hardwarestatusline.h hardwarestatusline.cpp
  robotinfoview.h robotinfoview.cpp
  robotresultbutton.h robotresultbutton.cpp
  telemetryplot.h telemetryplot.cpp
  calibratedialog.h calibratedialog.cpp
  trialbox.h trialbox.cpp
  trialprediction.h trialprediction.cpp
)
