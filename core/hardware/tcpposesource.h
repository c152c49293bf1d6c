// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "poselineparser.h"
#include "posesource.h"

#include <QTcpSocket>

namespace loco {

// Poses from a tracker that listens on TCP: connects and reads lines.
class TcpPoseSource final : public PoseSource
{
    Q_OBJECT
public:
    TcpPoseSource(QString host, quint16 port, QObject *parent = nullptr);

    void open() override;
    void close() override;
    bool isOpen() const override;
    QString url() const override;
    int malformedLines() const override { return m_malformed; }

private:
    void onReadyRead();

    QString m_host;
    quint16 m_port;
    QTcpSocket m_socket;
    PoseLineParser m_parser;
    int m_malformed = 0;
    bool m_closing = false;
};

} // namespace loco
