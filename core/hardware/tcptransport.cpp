// SPDX-License-Identifier: GPL-3.0-or-later
#include "tcptransport.h"

#include <QTcpSocket>

namespace loco {

TcpTransport::TcpTransport(QString host, quint16 port, QObject *parent)
    : Transport(parent), m_host(std::move(host)), m_port(port), m_socket(new QTcpSocket(this))
{
    wire();
}

TcpTransport::TcpTransport(QTcpSocket *accepted, QObject *parent)
    : Transport(parent), m_host(accepted->peerAddress().toString()), m_port(accepted->peerPort()),
      m_socket(accepted), m_open(true)
{
    accepted->setParent(this);
    wire();
}

void TcpTransport::wire()
{
    m_timeout.setSingleShot(true);
    connect(&m_timeout, &QTimer::timeout, this, [this] {
        m_socket->abort();
        Q_EMIT failed(QStringLiteral("connection timed out"));
    });
    connect(m_socket, &QTcpSocket::connected, this, [this] {
        m_timeout.stop();
        m_socket->setSocketOption(QAbstractSocket::LowDelayOption, 1); // small frames, sent at once
        m_open = true;
        Q_EMIT opened();
    });
    connect(m_socket, &QTcpSocket::readyRead, this, [this] { Q_EMIT received(m_socket->readAll()); });
    connect(m_socket, &QTcpSocket::disconnected, this, [this] {
        if (m_open) {
            m_open = false;
            Q_EMIT closed(QStringLiteral("connection closed by peer"));
        }
    });
    connect(m_socket, &QTcpSocket::errorOccurred, this, [this](QAbstractSocket::SocketError e) {
        if (e == QAbstractSocket::RemoteHostClosedError)
            return; // disconnected() reports it
        if (m_open) {
            m_open = false;
            Q_EMIT closed(m_socket->errorString());
        } else if (m_timeout.isActive()) {
            m_timeout.stop();
            Q_EMIT failed(m_socket->errorString());
        }
    });
}

void TcpTransport::open(int timeoutMs)
{
    if (m_open)
        return;
    m_socket->abort();
    m_timeout.start(timeoutMs);
    m_socket->connectToHost(m_host, m_port);
}

void TcpTransport::close()
{
    m_open = false;
    m_timeout.stop();
    m_socket->abort();
}

bool TcpTransport::isOpen() const
{
    return m_open;
}

void TcpTransport::write(const QByteArray &bytes)
{
    if (m_open)
        m_socket->write(bytes);
}

QString TcpTransport::peerName() const
{
    return QStringLiteral("tcp://%1:%2").arg(m_host).arg(m_port);
}

} // namespace loco
