// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "optim/progressrecord.h"

#include <QJsonObject>
#include <QString>

#include <vector>

namespace loco {

// Reads a history CSV as `loco optimize --history` writes it (columns by
// their header names; the estimated count, std, elapsed and remaining
// columns may be missing). False with "FILE:LINE: message" on bad input.
bool loadHistoryCsv(const QString &path, std::vector<ProgressRecord> &records, QString *error = nullptr);

// The history a checkpoint file (`--checkpoint`) holds; `description` gets
// its method, seed and problem, for a legend, and `problemIdentity` its
// "problem" object (what the run optimized: task, weights, training).
bool loadCheckpointHistory(const QString &path, std::vector<ProgressRecord> &records, QString *error = nullptr,
                           QString *description = nullptr, QJsonObject *problemIdentity = nullptr);

} // namespace loco
