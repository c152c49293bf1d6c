// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <QColor>

namespace loco {

// The colour of module `id` wherever modules are drawn (grid, 3D, plots), so
// a user recognises module 3 in every view.
QColor moduleColor(int id);
// The same hue strong enough for a thin plot line on white (the palette's
// colours are pastel fills).
QColor moduleLineColor(int id);

} // namespace loco
