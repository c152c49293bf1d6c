# SPDX-License-Identifier: GPL-3.0-or-later
# The Gaits dock: the table of the project's gaits under the built-in wave,
# its model, sorting and CSV, the background simulation that fills its
# values, and the parameter editor of the gait that plays.
target_sources(loco_widgets PRIVATE
  gaittablemodel.h gaittablemodel.cpp
  gaitsortproxy.h gaitsortproxy.cpp
  gaittablecsv.h gaittablecsv.cpp
  gaitmeasurejob.h gaitmeasurejob.cpp
  gaitmeasurer.h gaitmeasurer.cpp
  gaittable.h gaittable.cpp
  parametereditor.h parametereditor.cpp
)
