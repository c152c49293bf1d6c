// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "linkurl.h"

#include <QByteArray>
#include <QObject>

namespace loco {

// A byte pipe to one peer, TCP or serial alike; the protocol's framing
// makes them interchangeable. Lives in the thread of its event loop.
class Transport : public QObject
{
    Q_OBJECT
public:
    using QObject::QObject;
    ~Transport() override = default;

    // Connects (client side); opened() or failed() follows within timeoutMs.
    virtual void open(int timeoutMs) = 0;
    virtual void close() = 0;
    virtual bool isOpen() const = 0;
    virtual void write(const QByteArray &bytes) = 0;
    // "tcp://127.0.0.1:4000" or "serial:/dev/ttyUSB0", for messages.
    virtual QString peerName() const = 0;

    // A transport for a client to reach `url` (not yet open).
    static Transport *create(const LinkUrl &url, QObject *parent);

Q_SIGNALS:
    void opened();
    void received(const QByteArray &bytes);
    void closed(const QString &reason);   // after opened(): the link went away
    void failed(const QString &reason);   // open() did not succeed
};

} // namespace loco
