// SPDX-License-Identifier: GPL-3.0-or-later
#include "linklistener.h"

#include "serialtransport.h"
#include "tcptransport.h"

#include <QHostAddress>
#include <QTcpServer>
#include <QTcpSocket>
#include <QTimer>

namespace loco {

LinkListener::LinkListener(QObject *parent) : QObject(parent) {}

Result<void> LinkListener::listen(const LinkUrl &url)
{
    if (url.kind == LinkUrl::Kind::Tcp) {
        m_server = new QTcpServer(this);
        const QHostAddress address = url.host == QLatin1String("localhost") ? QHostAddress(QHostAddress::LocalHost)
                                                                             : QHostAddress(url.host);
        if (address.isNull())
            return plainError(QStringLiteral("'%1' is not an IP address to listen on").arg(url.host).toStdString());
        if (!m_server->listen(address, url.port))
            return plainError(
                QStringLiteral("cannot listen on %1: %2").arg(url.toString(), m_server->errorString()).toStdString());
        LinkUrl bound = url;
        bound.port = m_server->serverPort();
        m_bound = bound.toString();
        connect(m_server, &QTcpServer::newConnection, this, [this] {
            while (QTcpSocket *socket = m_server->nextPendingConnection()) {
                socket->setSocketOption(QAbstractSocket::LowDelayOption, 1);
                Q_EMIT newTransport(new TcpTransport(socket, this));
            }
        });
        return success();
    }
    auto *serial = new SerialTransport(url.device, url.baud, this);
    serial->open(0);
    // SerialTransport reports through the event loop; check the device now.
    if (!serial->isOpen()) {
        delete serial;
        return plainError(QStringLiteral("cannot open %1").arg(url.device).toStdString());
    }
    m_bound = url.toString();
    QTimer::singleShot(0, this, [this, serial] { Q_EMIT newTransport(serial); });
    return success();
}

} // namespace loco
