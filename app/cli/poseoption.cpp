// SPDX-License-Identifier: GPL-3.0-or-later
#include "poseoption.h"

#include "clisupport.h"
#include "hardware/linkurl.h"
#include "hardware/poseurl.h"
#include "qtstring.h"

namespace loco::cli {

std::optional<QString> poseSourceUrl(const QCommandLineParser &parser, const QString &verb)
{
    if (parser.isSet(QStringLiteral("pose-from"))) {
        const QString text = parser.value(QStringLiteral("pose-from"));
        if (auto url = PoseUrl::parse(text); !url) {
            printUsageError(verb, QStringLiteral("--pose-from %1").arg(qs(url.error().message)));
            return std::nullopt;
        }
        return text;
    }
    const auto link = LinkUrl::parse(parser.value(QStringLiteral("to")));
    if (!link || link->kind != LinkUrl::Kind::Tcp) {
        printUsageError(verb, QStringLiteral("a robot on a serial line has no tracker beside its link; name one with "
                                             "--pose-from tcp://HOST:PORT or udp://HOST:PORT"));
        return std::nullopt;
    }
    return PoseUrl::besideLink(link->host, link->port).toString();
}

} // namespace loco::cli
