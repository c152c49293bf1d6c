// SPDX-License-Identifier: GPL-3.0-or-later
#include "tcpposesource.h"

namespace loco {

TcpPoseSource::TcpPoseSource(QString host, quint16 port, QObject *parent)
    : PoseSource(parent), m_host(std::move(host)), m_port(port)
{
    connect(&m_socket, &QTcpSocket::connected, this, &PoseSource::opened);
    connect(&m_socket, &QTcpSocket::readyRead, this, &TcpPoseSource::onReadyRead);
    connect(&m_socket, &QTcpSocket::errorOccurred, this, [this](QAbstractSocket::SocketError) {
        if (!m_closing)
            Q_EMIT errorOccurred(QStringLiteral("pose source %1: %2").arg(url(), m_socket.errorString()));
    });
}

void TcpPoseSource::open()
{
    m_closing = false;
    m_parser = PoseLineParser();
    m_socket.abort();
    m_socket.connectToHost(m_host, m_port);
}

void TcpPoseSource::close()
{
    m_closing = true;
    m_socket.abort();
}

bool TcpPoseSource::isOpen() const
{
    return m_socket.state() == QAbstractSocket::ConnectedState;
}

QString TcpPoseSource::url() const
{
    return QStringLiteral("tcp://%1:%2").arg(m_host).arg(m_port);
}

void TcpPoseSource::onReadyRead()
{
    const QByteArray bytes = m_socket.readAll();
    const auto out = m_parser.feed(std::string_view(bytes.constData(), static_cast<std::size_t>(bytes.size())));
    for (const PoseLineProblem &p : out.problems) {
        // The first bad line says what is wrong; a bridge that writes only
        // bad lines would otherwise flood the user at its frame rate.
        if (m_malformed++ == 0)
            Q_EMIT errorOccurred(QStringLiteral("pose source %1: line %2: %3 (skipped; further bad lines are skipped silently)")
                                     .arg(url())
                                     .arg(p.line)
                                     .arg(QString::fromStdString(p.message)));
    }
    for (const PoseSample &s : out.samples)
        Q_EMIT poseReceived(s);
}

} // namespace loco
