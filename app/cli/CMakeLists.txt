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
)
# Verb groups add their sources from their own list files.
include(${CMAKE_CURRENT_SOURCE_DIR}/hardwarecommands.cmake OPTIONAL)
include(${CMAKE_CURRENT_SOURCE_DIR}/exportcommand.cmake OPTIONAL)
include(${CMAKE_CURRENT_SOURCE_DIR}/experimentcommand.cmake OPTIONAL)
include(${CMAKE_CURRENT_SOURCE_DIR}/reportcommand.cmake OPTIONAL)
# QtGui only for QImage (PNG frames); GL goes through OSMesa regardless.
target_link_libraries(loco PRIVATE loco_core Qt6::Gui)
