// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "result.h"

#include <QString>

#include <cstdint>

namespace loco {

// Where a robot link goes, in the one syntax every command uses:
//   tcp://HOST:PORT              (PORT 0 when listening: any free port)
//   serial:DEVICE[?baud=N]       (default 115200 baud, 8N1, no flow control)
struct LinkUrl
{
    enum class Kind { Tcp, Serial };
    Kind kind = Kind::Tcp;
    QString host;          // tcp
    std::uint16_t port = 0; // tcp
    QString device;        // serial
    qint32 baud = 115200;  // serial

    QString toString() const;
    // An error (of no file; the message quotes the text) when the text is
    // not a link URL.
    static Result<LinkUrl> parse(const QString &text);
};

} // namespace loco
