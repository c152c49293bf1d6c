// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "result.h"

#include <QString>

#include <cstdint>

namespace loco {

// Where poses come from or go to (docs/pose-source.md):
//   tcp://HOST:PORT   a stream of lines (the tracker listens, the studio connects)
//   udp://HOST:PORT   one or more lines per datagram (the studio binds HOST:PORT)
struct PoseUrl
{
    enum class Kind { Tcp, Udp };
    Kind kind = Kind::Tcp;
    QString host;
    std::uint16_t port = 0;

    QString toString() const;
    static Result<PoseUrl> parse(const QString &text);
    // The tracker of a robot linked at `linkHost`:`linkPort` when nobody
    // names one: TCP on the same host, the link port + 1.
    static PoseUrl besideLink(const QString &linkHost, std::uint16_t linkPort);
};

} // namespace loco
