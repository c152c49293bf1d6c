#pragma once

#include <QString>

#include <cstdint>
#include <optional>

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
    // nullopt with `error` set when the text is not a link URL.
    static std::optional<LinkUrl> parse(const QString &text, QString &error);
};

} // namespace loco
