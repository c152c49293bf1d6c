// SPDX-License-Identifier: GPL-3.0-or-later
#include "poseurl.h"

namespace loco {

QString PoseUrl::toString() const
{
    return QStringLiteral("%1://%2:%3").arg(kind == Kind::Tcp ? QLatin1String("tcp") : QLatin1String("udp"), host).arg(port);
}

Result<PoseUrl> PoseUrl::parse(const QString &text)
{
    PoseUrl url;
    QString rest;
    if (text.startsWith(QLatin1String("tcp://"))) {
        rest = text.mid(6);
    } else if (text.startsWith(QLatin1String("udp://"))) {
        url.kind = Kind::Udp;
        rest = text.mid(6);
    } else {
        return plainError(QStringLiteral("'%1': expected tcp://HOST:PORT or udp://HOST:PORT").arg(text).toStdString());
    }
    const qsizetype colon = rest.lastIndexOf(QLatin1Char(':'));
    if (colon <= 0)
        return plainError(QStringLiteral("'%1': expected a host and a port, HOST:PORT").arg(text).toStdString());
    url.host = rest.left(colon);
    if (url.host.startsWith(QLatin1Char('[')) && url.host.endsWith(QLatin1Char(']')))
        url.host = url.host.mid(1, url.host.size() - 2);
    bool ok = false;
    const uint port = rest.mid(colon + 1).toUInt(&ok);
    if (!ok || port > 65535)
        return plainError(QStringLiteral("'%1': port must be 0..65535").arg(text).toStdString());
    url.port = static_cast<std::uint16_t>(port);
    return url;
}

PoseUrl PoseUrl::besideLink(const QString &linkHost, std::uint16_t linkPort)
{
    PoseUrl url;
    url.host = linkHost;
    url.port = linkPort == 0 || linkPort == 65535 ? 0 : static_cast<std::uint16_t>(linkPort + 1);
    return url;
}

} // namespace loco
