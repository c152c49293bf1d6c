// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <QString>

namespace loco {

// The Optimizer dock's label of a settings field ("sim.friction" →
// "Friction", "seed" → "Seed"), in the current language, for the Undo
// menu's "Change “Friction”". The key itself when the field has no label.
QString settingFieldName(const QString &field);

} // namespace loco
