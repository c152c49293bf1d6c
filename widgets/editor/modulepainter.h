// SPDX-License-Identifier: GPL-3.0-or-later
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
// ring for yaw), an arrow towards the head face and, when `numbered`, the
// number in the body half. `id` 0 draws a neutral, unnumbered module
// (palette icons, previews).
void paintModule(QPainter &painter, const QRectF &rect, Orientation orientation, int id, bool numbered = true);

// Module numbers are read, not guessed: at least this many pixels tall
// (the 9 pt interface text at 96 dpi), else not drawn at all.
constexpr int kMinNumberPixels = 12;
// The pixel size of a module's number in a module square `side` pixels
// wide: 45 % of it, so it grows with the zoom; 0 when the square cannot
// hold kMinNumberPixels.
int moduleNumberPixelSize(double side);
// Draws module `id`'s number in the body half of its square, dark or light
// as `background` needs, with a halo of the other so it reads over the
// hinge mark and over a failure's hatching too.
void paintModuleNumber(QPainter &painter, const QRectF &rect, Orientation orientation, int id, const QColor &background);

// A palette icon: the module glyph of an orientation, or an eraser for nullopt.
QIcon orientationIcon(std::optional<Orientation> orientation, int size);

// A small picture of a grid's modules, for list icons.
QPixmap cellsThumbnail(const GridCells &cells, int size);

} // namespace loco
