// SPDX-License-Identifier: GPL-3.0-or-later
#include "serialtransport.h"

#include <QSerialPort>
#include <QTimer>

namespace loco {

SerialTransport::SerialTransport(QString device, qint32 baud, QObject *parent)
    : Transport(parent), m_device(std::move(device)), m_baud(baud), m_port(new QSerialPort(this))
{
    connect(m_port, &QSerialPort::readyRead, this, [this] { Q_EMIT received(m_port->readAll()); });
    connect(m_port, &QSerialPort::errorOccurred, this, [this](QSerialPort::SerialPortError e) {
        if (e == QSerialPort::ResourceError && m_port->isOpen()) {
            const QString reason = m_port->errorString();
            m_port->close();
            Q_EMIT closed(reason);
        }
    });
}

void SerialTransport::open(int timeoutMs)
{
    (void)timeoutMs; // opening a device does not wait for a peer
    if (m_port->isOpen())
        return;
    m_port->setPortName(m_device);
    if (!m_port->open(QIODevice::ReadWrite)) {
        const QString reason = m_port->errorString();
        QTimer::singleShot(0, this, [this, reason] { Q_EMIT failed(reason); });
        return;
    }
    m_port->setBaudRate(m_baud);
    m_port->setDataBits(QSerialPort::Data8);
    m_port->setParity(QSerialPort::NoParity);
    m_port->setStopBits(QSerialPort::OneStop);
    m_port->setFlowControl(QSerialPort::NoFlowControl);
    m_port->clear();
    QTimer::singleShot(0, this, [this] { Q_EMIT opened(); });
}

void SerialTransport::close()
{
    if (m_port->isOpen())
        m_port->close();
}

bool SerialTransport::isOpen() const
{
    return m_port->isOpen();
}

void SerialTransport::write(const QByteArray &bytes)
{
    if (m_port->isOpen())
        m_port->write(bytes);
}

QString SerialTransport::peerName() const
{
    return QStringLiteral("serial:%1").arg(m_device);
}

} // namespace loco
