// SPDX-License-Identifier: GPL-3.0-or-later
#include "linkurl.h"

#include <QStringList>

namespace loco {

QString LinkUrl::toString() const
{
    if (kind == Kind::Tcp)
        return QStringLiteral("tcp://%1:%2").arg(host).arg(port);
    return QStringLiteral("serial:%1?baud=%2").arg(device).arg(baud);
}

Result<LinkUrl> LinkUrl::parse(const QString &text)
{
    const auto bad = [](const QString &message) { return plainError(message.toStdString()); };
    LinkUrl url;
    if (text.startsWith(QLatin1String("tcp://"))) {
        const QString rest = text.mid(6);
        const qsizetype colon = rest.lastIndexOf(QLatin1Char(':'));
        if (colon <= 0)
            return bad(QStringLiteral("'%1': expected tcp://HOST:PORT").arg(text));
        url.host = rest.left(colon);
        if (url.host.startsWith(QLatin1Char('[')) && url.host.endsWith(QLatin1Char(']')))
            url.host = url.host.mid(1, url.host.size() - 2);
        bool ok = false;
        const uint port = rest.mid(colon + 1).toUInt(&ok);
        if (!ok || port > 65535)
            return bad(QStringLiteral("'%1': port must be 0..65535").arg(text));
        url.port = static_cast<std::uint16_t>(port);
        return url;
    }
    if (text.startsWith(QLatin1String("serial:"))) {
        url.kind = Kind::Serial;
        QString rest = text.mid(7);
        const qsizetype q = rest.indexOf(QLatin1Char('?'));
        if (q >= 0) {
            const QString query = rest.mid(q + 1);
            rest = rest.left(q);
            for (const QString &item : query.split(QLatin1Char('&'), Qt::SkipEmptyParts)) {
                const QString key = item.section(QLatin1Char('='), 0, 0);
                const QString value = item.section(QLatin1Char('='), 1);
                if (key != QLatin1String("baud"))
                    return bad(QStringLiteral("'%1': unknown option '%2'; only baud=N").arg(text, key));
                bool ok = false;
                url.baud = value.toInt(&ok);
                if (!ok || url.baud < 50 || url.baud > 4000000)
                    return bad(QStringLiteral("'%1': baud must be 50..4000000").arg(text));
            }
        }
        if (rest.isEmpty())
            return bad(QStringLiteral("'%1': expected serial:DEVICE[?baud=N]").arg(text));
        url.device = rest;
        return url;
    }
    return bad(QStringLiteral("'%1': expected tcp://HOST:PORT or serial:DEVICE[?baud=N]").arg(text));
}

} // namespace loco
