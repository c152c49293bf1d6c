// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <QByteArray>

#include <cstddef>
#include <optional>

namespace loco {

// A finished run as the bytes of its files, so every process writes exactly
// what the one that ran it produced (MPI workers send these to rank 0).
struct RunResult
{
    std::size_t index = 0;
    QByteArray runJson;       // run.json
    QByteArray historyCsv;    // history.csv
    QByteArray bestJson;      // best.json
    QByteArray failuresCsv;   // failures.csv; empty when the study has none

    QByteArray serialize() const;
    static std::optional<RunResult> deserialize(const QByteArray &bytes);
};

} // namespace loco
