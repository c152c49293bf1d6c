# Failure panel, failure matrix, gait table, parameter editor and signals plot.
target_sources(loco_widgets PRIVATE
  failurematrix.h
  failurematrixjob.h failurematrixjob.cpp
  failurematrixplot.h failurematrixplot.cpp
  failurepanel.h failurepanel.cpp
  gaittablemodel.h gaittablemodel.cpp
  gaittable.h gaittable.cpp
  parametereditor.h parametereditor.cpp
  signalsjob.h signalsjob.cpp
  signalsplot.h signalsplot.cpp
  spectrum.h spectrum.cpp
  wavegait.h wavegait.cpp
)
# The amplitude spectrum of the signals plot.
find_package(PkgConfig REQUIRED)
pkg_check_modules(FFTW3 REQUIRED IMPORTED_TARGET GLOBAL fftw3)
target_link_libraries(loco_widgets PRIVATE PkgConfig::FFTW3)
