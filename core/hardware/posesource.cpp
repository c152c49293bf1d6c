// SPDX-License-Identifier: GPL-3.0-or-later
#include "posesource.h"

#include "poseurl.h"
#include "tcpposesource.h"
#include "udpposesource.h"

namespace loco {

Result<std::unique_ptr<PoseSource>> makePoseSource(const QString &url)
{
    auto parsed = PoseUrl::parse(url);
    if (!parsed)
        return parsed.error();
    std::unique_ptr<PoseSource> source;
    if (parsed->kind == PoseUrl::Kind::Tcp)
        source = std::make_unique<TcpPoseSource>(parsed->host, parsed->port);
    else
        source = std::make_unique<UdpPoseSource>(parsed->host, parsed->port);
    return source;
}

} // namespace loco
