# The Gaits dock: the table of the project's gaits under the built-in wave,
# its model, and the parameter editor of the gait that plays.
target_sources(loco_widgets PRIVATE
  gaittablemodel.h gaittablemodel.cpp
  gaittable.h gaittable.cpp
  parametereditor.h parametereditor.cpp
)
