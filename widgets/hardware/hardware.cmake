# The Hardware panel: robot link, push / start / stop / emergency stop, and
# the telemetry plot against the simulation.
target_sources(loco_widgets PRIVATE
  hardware/hardwarepanel.h hardware/hardwarepanel.cpp
  hardware/robotinfoview.h hardware/robotinfoview.cpp
  hardware/setpointstreamer.h hardware/setpointstreamer.cpp
  hardware/telemetryplot.h hardware/telemetryplot.cpp
)
