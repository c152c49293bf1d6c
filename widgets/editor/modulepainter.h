#pragma once

#include "organism/orientation.h"
#include "document/studiodocument.h"

#include <QIcon>
#include <QPixmap>

#include <optional>

class QPainter;
class QRectF;

namespace loco {

// Draws one module the way every grid view shows it: a rounded square in the
// module's colour, its head half shaded, the hinge axis (a line for pitch, a
// ring for yaw), an arrow towards the head face and the number in the body
// half. `id` 0 draws a neutral, unnumbered module (palette icons, previews).
void paintModule(QPainter &painter, const QRectF &rect, Orientation orientation, int id);

// A palette icon: the module glyph of an orientation, or an eraser for nullopt.
QIcon orientationIcon(std::optional<Orientation> orientation, int size);

// A small picture of a grid's modules, for list icons.
QPixmap cellsThumbnail(const GridCells &cells, int size);

} // namespace loco
