#include "linklistener.h"

#include "serialtransport.h"
#include "tcptransport.h"

#include <QHostAddress>
#include <QTcpServer>
#include <QTcpSocket>
#include <QTimer>

namespace loco {

LinkListener::LinkListener(QObject *parent) : QObject(parent) {}

bool LinkListener::listen(const LinkUrl &url, QString &error)
{
    if (url.kind == LinkUrl::Kind::Tcp) {
        m_server = new QTcpServer(this);
        const QHostAddress address = url.host == QLatin1String("localhost") ? QHostAddress(QHostAddress::LocalHost)
                                                                             : QHostAddress(url.host);
        if (address.isNull()) {
            error = QStringLiteral("'%1' is not an IP address to listen on").arg(url.host);
            return false;
        }
        if (!m_server->listen(address, url.port)) {
            error = QStringLiteral("cannot listen on %1: %2").arg(url.toString(), m_server->errorString());
            return false;
        }
        LinkUrl bound = url;
        bound.port = m_server->serverPort();
        m_bound = bound.toString();
        connect(m_server, &QTcpServer::newConnection, this, [this] {
            while (QTcpSocket *socket = m_server->nextPendingConnection()) {
                socket->setSocketOption(QAbstractSocket::LowDelayOption, 1);
                Q_EMIT newTransport(new TcpTransport(socket, this));
            }
        });
        return true;
    }
    auto *serial = new SerialTransport(url.device, url.baud, this);
    serial->open(0);
    // SerialTransport reports through the event loop; check the device now.
    if (!serial->isOpen()) {
        error = QStringLiteral("cannot open %1").arg(url.device);
        delete serial;
        return false;
    }
    m_bound = url.toString();
    QTimer::singleShot(0, this, [this, serial] { Q_EMIT newTransport(serial); });
    return true;
}

} // namespace loco
