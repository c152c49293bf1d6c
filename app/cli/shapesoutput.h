// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "result.h"
#include "shapes/shapesearch.h"

#include <QString>

namespace loco::cli {

// What `loco shapes --out DIR` holds (docs/shapes.md): per shape
// shape-K.grid, shape-K.gait.json and shape-K.png; ranking.csv,
// ranking.json and index.html. Each returns the first file it could not
// write.

// The shape's robot and best gait (atomic writes).
Result<void> writeShapeFiles(const QString &dir, const ShapeResult &shape);

// ranking.csv and ranking.json, best first; the JSON also records the
// settings, limits, seed, tool and the plan reached.
Result<void> writeRanking(const QString &dir, const ShapeSearch &search, bool finished);

// A thumbnail per shape (its first simulated instant, rendered offscreen)
// and index.html: the gallery, best first, with fitness bars and budgets.
// No JavaScript: inline CSS and SVG.
Result<void> writeGallery(const QString &dir, const ShapeSearch &search, bool finished);

} // namespace loco::cli
