# SPDX-License-Identifier: GPL-3.0-or-later
add_executable(loco
  main.cpp
  exitcode.h
  validatecommand.h validatecommand.cpp
  infocommand.h infocommand.cpp
  clisupport.h clisupport.cpp
  gaitcommand.h gaitcommand.cpp
  simulatecommand.h simulatecommand.cpp
  gaitsetup.h gaitsetup.cpp
  rendercommand.h rendercommand.cpp
  benchcommand.h benchcommand.cpp
  interruption.h interruption.cpp
  progressbar.h progressbar.cpp
  optimizecommand.h optimizecommand.cpp
  physicsoptions.h physicsoptions.cpp
  failurescommand.h failurescommand.cpp
  librarycommand.h librarycommand.cpp
)
# The hardware verbs: push, stop, set-failed, telemetry, robot-info (docs/protocol.md),
# trial (docs/pose-source.md).
target_sources(loco PRIVATE
  linkcommand.h linkcommand.cpp
  pushcommand.h pushcommand.cpp
  pushlibrary.h pushlibrary.cpp
  stopcommand.h stopcommand.cpp
  setfailedcommand.h setfailedcommand.cpp
  telemetrycommand.h telemetrycommand.cpp
  robotinfocommand.h robotinfocommand.cpp
  paircommand.h paircommand.cpp
  calibratecommand.h calibratecommand.cpp
  trialcommand.h trialcommand.cpp
  trialwindow.h trialwindow.cpp
  poseoption.h poseoption.cpp
)
target_link_libraries(loco PRIVATE Qt6::Network Qt6::SerialPort)
# loco export urdf | mjcf | c (docs/export.md).
target_sources(loco PRIVATE exportcommand.h exportcommand.cpp)
# loco experiment: the study runner. MPI distribution (of a study's runs, and
# of one optimization's batches) only where MPI is found.
target_sources(loco PRIVATE
  experimentcommand.h experimentcommand.cpp)
find_package(MPI COMPONENTS C QUIET)
if(MPI_C_FOUND)
  target_sources(loco PRIVATE
    mpisession.h mpisession.cpp
    mpischeduler.h mpischeduler.cpp
    mpibatchspreader.h mpibatchspreader.cpp
    mpishapespreader.h mpishapespreader.cpp)
  # The C API only: mpi.h in C++ would otherwise pull in the removed C++ bindings.
  target_compile_definitions(loco PRIVATE LOCO_HAVE_MPI OMPI_SKIP_MPICXX=1 MPICH_SKIP_MPICXX=1)
  target_link_libraries(loco PRIVATE MPI::MPI_C)
endif()
# QtGui only for QImage (PNG frames); GL goes through OSMesa regardless.
target_link_libraries(loco PRIVATE loco_core Qt6::Gui)
# `loco report` (and `experiment`, which writes its report): the report
# library draws with QCustomPlot, so those two verbs create a QApplication,
# on the offscreen platform when there is no display (main.cpp).
target_sources(loco PRIVATE
  reportcommand.h reportcommand.cpp)
target_link_libraries(loco PRIVATE loco_report)
# loco shapes (docs/shapes.md): thumbnails through OSMesa, PNG through QImage.
target_sources(loco PRIVATE shapescommand.h shapescommand.cpp shapesoutput.h shapesoutput.cpp)
# loco refine (docs/refinement.md): --emulate steps loco-robotd's own plant in process.
target_sources(loco PRIVATE refinecommand.h refinecommand.cpp ../robotd/plantfactory.h ../robotd/plantfactory.cpp)
if(TARGET loco_mujoco)
  target_link_libraries(loco PRIVATE loco_mujoco)
endif()
