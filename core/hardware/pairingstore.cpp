// SPDX-License-Identifier: GPL-3.0-or-later
#include "pairingstore.h"

#include "boundedfile.h"

#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QSettings>
#include <QStandardPaths>

namespace loco {

namespace {

// Robot ids are free text; QSettings keys must not contain '/' or '\'.
QString settingsKey(const std::string &robotId)
{
    return QStringLiteral("robots/") + QString::fromLatin1(QByteArray::fromStdString(robotId).toHex());
}

} // namespace

PairingStore::PairingStore(QString path) : m_path(std::move(path)) {}

QString PairingStore::defaultPath()
{
    return QStandardPaths::writableLocation(QStandardPaths::GenericConfigLocation)
           + QStringLiteral("/LocoStudio/robot-keys.ini");
}

std::optional<LinkKey> PairingStore::key(const std::string &robotId) const
{
    // Read as QSettings writes it ([robots], then NAME=VALUE lines, names and
    // keys in hex), but through the bounded reader: a wrong path cannot hang
    // or fill memory.
    const Result<QByteArray> bytes = readBoundedFile(m_path, files::kPairingStore);
    if (!bytes)
        return std::nullopt;
    const QString wanted = settingsKey(robotId).section(QLatin1Char('/'), 1);
    bool inRobots = false;
    for (const QByteArray &raw : bytes->split('\n')) {
        const QString line = QString::fromUtf8(raw).trimmed();
        if (line.startsWith(QLatin1Char('['))) {
            inRobots = line == QLatin1String("[robots]");
            continue;
        }
        const qsizetype equals = line.indexOf(QLatin1Char('='));
        if (inRobots && equals > 0 && line.left(equals).trimmed() == wanted)
            return LinkKey::fromText(line.mid(equals + 1).trimmed());
    }
    return std::nullopt;
}

Result<void> PairingStore::setKey(const std::string &robotId, const LinkKey &key) const
{
    if (!QDir().mkpath(QFileInfo(m_path).absolutePath()))
        return plainError("cannot create " + QFileInfo(m_path).absolutePath().toStdString());
    // Owner-only from the start: the file holds secrets.
    if (!QFileInfo::exists(m_path)) {
        QFile file(m_path);
        if (!file.open(QIODevice::WriteOnly))
            return Error{m_path.toStdString(), 0, 0, file.errorString().toStdString()};
    }
    QFile::setPermissions(m_path, QFileDevice::ReadOwner | QFileDevice::WriteOwner);
    QSettings settings(m_path, QSettings::IniFormat);
    settings.setValue(settingsKey(robotId), key.toHex());
    settings.setValue(settingsKey(robotId) + QStringLiteral("-id"), QString::fromStdString(robotId));
    settings.sync();
    if (settings.status() != QSettings::NoError)
        return Error{m_path.toStdString(), 0, 0, "cannot write the pairing"};
    QFile::setPermissions(m_path, QFileDevice::ReadOwner | QFileDevice::WriteOwner);
    return success();
}

} // namespace loco
