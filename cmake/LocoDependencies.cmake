# SPDX-License-Identifier: GPL-3.0-or-later
# Every dependency comes from a Debian 12 package (see locostudio.sh); all are
# found here, even those no code uses yet, so a fresh machine proves the set.
find_package(Qt6 6.4 REQUIRED COMPONENTS Core Gui Widgets PrintSupport Svg Network SerialPort Test LinguistTools)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(ZLIB REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(ODE REQUIRED IMPORTED_TARGET ode)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
if(NOT LOCO_FUZZ)
  find_package(QCustomPlotQt6 REQUIRED)
endif()
if(LOCO_BUILD_TESTS)
  find_package(GTest REQUIRED)
  find_package(benchmark REQUIRED)
endif()
