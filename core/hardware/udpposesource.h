// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "poselineparser.h"
#include "posesource.h"

#include <QUdpSocket>

#include <map>

namespace loco {

// Poses in UDP datagrams: binds HOST:PORT (port 0: any free port,
// boundPort() says which) and reads each datagram as whole lines.
class UdpPoseSource final : public PoseSource
{
    Q_OBJECT
public:
    UdpPoseSource(QString host, quint16 port, QObject *parent = nullptr);

    void open() override;
    void close() override;
    bool isOpen() const override;
    QString url() const override;
    int malformedLines() const override { return m_malformed; }
    quint16 boundPort() const { return m_socket.localPort(); }

private:
    void onReadyRead();

    QString m_host;
    quint16 m_port;
    QUdpSocket m_socket;
    // Line numbers count per sender: a message names the line of that peer.
    std::map<QString, PoseLineParser> m_parsers;
    int m_malformed = 0;
};

} // namespace loco
