// SPDX-License-Identifier: GPL-3.0-or-later
#include "udpposesource.h"

#include <QHostAddress>
#include <QNetworkDatagram>
#include <QTimer>

namespace loco {

namespace {

constexpr int kMaxSenders = 16; // parsers kept; beyond, the oldest peer's count restarts

} // namespace

UdpPoseSource::UdpPoseSource(QString host, quint16 port, QObject *parent)
    : PoseSource(parent), m_host(std::move(host)), m_port(port)
{
    connect(&m_socket, &QUdpSocket::readyRead, this, &UdpPoseSource::onReadyRead);
}

void UdpPoseSource::open()
{
    m_socket.abort();
    m_parsers.clear();
    const QHostAddress address(m_host == QLatin1String("localhost") ? QStringLiteral("127.0.0.1") : m_host);
    if (address.isNull()) {
        // Signals from open() arrive after it returns, as the TCP source's do.
        QTimer::singleShot(0, this, [this] {
            Q_EMIT errorOccurred(QStringLiteral("pose source %1: '%2' is no local address to bind").arg(url(), m_host));
        });
        return;
    }
    if (!m_socket.bind(address, m_port)) {
        const QString why = m_socket.errorString();
        QTimer::singleShot(0, this, [this, why] { Q_EMIT errorOccurred(QStringLiteral("pose source %1: %2").arg(url(), why)); });
        return;
    }
    QTimer::singleShot(0, this, &PoseSource::opened);
}

void UdpPoseSource::close()
{
    m_socket.abort();
}

bool UdpPoseSource::isOpen() const
{
    return m_socket.state() == QAbstractSocket::BoundState;
}

QString UdpPoseSource::url() const
{
    return QStringLiteral("udp://%1:%2").arg(m_host).arg(isOpen() ? m_socket.localPort() : m_port);
}

void UdpPoseSource::onReadyRead()
{
    while (m_socket.hasPendingDatagrams()) {
        const QNetworkDatagram datagram = m_socket.receiveDatagram(65536);
        const QString peer = QStringLiteral("%1:%2").arg(datagram.senderAddress().toString()).arg(datagram.senderPort());
        if (!m_parsers.count(peer) && m_parsers.size() >= std::size_t(kMaxSenders))
            m_parsers.erase(m_parsers.begin());
        const QByteArray bytes = datagram.data();
        const auto out = m_parsers[peer].feedDatagram(
            std::string_view(bytes.constData(), static_cast<std::size_t>(bytes.size())));
        for (const PoseLineProblem &p : out.problems) {
            if (m_malformed++ == 0)
                Q_EMIT errorOccurred(
                    QStringLiteral("pose source %1: from %2, line %3: %4 (skipped; further bad lines are skipped silently)")
                        .arg(url(), peer)
                        .arg(p.line)
                        .arg(QString::fromStdString(p.message)));
        }
        for (const PoseSample &s : out.samples)
            Q_EMIT poseReceived(s);
    }
}

} // namespace loco
