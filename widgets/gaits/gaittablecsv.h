// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <QString>

#include <vector>

namespace loco {

class GaitTableModel;

// The gait table as CSV: a header row of GaitTableModel::exportHeader(),
// then one row per listed row in `rows` (model rows, in the order the view
// shows them). Numbers are written with '.' whatever the locale and with
// the shortest digits that read back to the same double; unknown values
// are empty; text is quoted when it holds a comma, a quote or a line break.
QString gaitTableCsv(const GaitTableModel &model, const std::vector<int> &rows);

} // namespace loco
