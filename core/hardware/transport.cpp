// SPDX-License-Identifier: GPL-3.0-or-later
#include "transport.h"

#include "serialtransport.h"
#include "tcptransport.h"

namespace loco {

Transport *Transport::create(const LinkUrl &url, QObject *parent)
{
    if (url.kind == LinkUrl::Kind::Serial)
        return new SerialTransport(url.device, url.baud, parent);
    return new TcpTransport(url.host, url.port, parent);
}

} // namespace loco
