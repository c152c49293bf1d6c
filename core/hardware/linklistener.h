// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "linkurl.h"
#include "result.h"

#include <QObject>

class QTcpServer;

namespace loco {

class Transport;

// The robot's end of links: accepts TCP connections, or opens a serial
// device once (a serial line is one peer for ever).
class LinkListener final : public QObject
{
    Q_OBJECT
public:
    explicit LinkListener(QObject *parent = nullptr);

    // An error (of no file) when it cannot listen or open.
    Result<void> listen(const LinkUrl &url);
    // The URL actually bound (the real port when asked for port 0).
    QString boundUrl() const { return m_bound; }

Q_SIGNALS:
    // A new open peer, parented to the listener; it deletes itself on close.
    void newTransport(loco::Transport *transport);

private:
    QTcpServer *m_server = nullptr;
    QString m_bound;
};

} // namespace loco
