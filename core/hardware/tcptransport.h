// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "transport.h"

#include <QTimer>

class QTcpSocket;

namespace loco {

// TCP: a client socket it connects itself, or one a server accepted.
class TcpTransport final : public Transport
{
    Q_OBJECT
public:
    TcpTransport(QString host, quint16 port, QObject *parent);
    // Takes over a connected socket (server side).
    TcpTransport(QTcpSocket *accepted, QObject *parent);

    void open(int timeoutMs) override;
    void close() override;
    bool isOpen() const override;
    void write(const QByteArray &bytes) override;
    QString peerName() const override;

private:
    void wire();

    QString m_host;
    quint16 m_port = 0;
    QTcpSocket *m_socket = nullptr;
    QTimer m_timeout;
    bool m_open = false;
};

} // namespace loco
