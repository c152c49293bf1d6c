// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <QString>

#include <string>

namespace loco {

// What went wrong with a request: the key it concerns, as written in the
// request's JSON ("sim.friction", "weights", "iterations", ...), and a
// message that names the allowed values. The error type of the request's
// Results: its place is a key, not a file.
struct RequestError
{
    std::string key;
    QString message;
    // "sim.friction must be in [0, 10]"; the message alone for whole-request problems.
    QString text() const;
};

} // namespace loco
