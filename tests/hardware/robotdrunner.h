// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Starts the real loco-robotd and runs the real loco verbs against it.
#include <QCryptographicHash>
#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QRegularExpression>
#include <QTemporaryDir>
#include <QThread>

#include "../support/boundedprocess.h"

#include <gtest/gtest.h>

#include <memory>

namespace loco::hwtest {

inline const QString kSourceDir = QStringLiteral(LOCO_SOURCE_DIR);

// Keys and pairings of this test process and the programs it starts live in
// a scratch home, never the user's.
inline const bool kScratchHome = [] {
    static QTemporaryDir home;
    qputenv("XDG_CONFIG_HOME", home.filePath(QStringLiteral("config")).toLocal8Bit());
    qputenv("XDG_DATA_HOME", home.filePath(QStringLiteral("data")).toLocal8Bit());
    return true;
}();

struct LocoRun
{
    int exitCode = -1;
    QString out;
    QString err;
};

// loco with arguments, bounded in time.
inline LocoRun runLoco(const QStringList &arguments, int timeoutMs = 30000)
{
    const testsupport::ProcessRun run = testsupport::runBounded(QStringLiteral(LOCO_BIN), arguments, timeoutMs, kSourceDir);
    return {run.exitedNormally ? run.exitCode : -1, QString::fromUtf8(run.out), QString::fromUtf8(run.err)};
}

// A running loco-robotd; its URL is what it printed ("listening URL", then
// "pose URL" when it has a tracker).
class Robotd
{
public:
    // Unpaired on loopback TCP (--no-key) unless the arguments give a key file.
    bool start(QStringList arguments)
    {
        const int listen = int(arguments.indexOf(QStringLiteral("--listen")));
        const bool serial = listen >= 0 && listen + 1 < arguments.size() && arguments[listen + 1].startsWith(QLatin1String("serial:"));
        if (!arguments.contains(QStringLiteral("--key-file")) && !serial)
            arguments << QStringLiteral("--no-key");
        if (serial && !arguments.contains(QStringLiteral("--key-file")))
            arguments << QStringLiteral("--key-file") << keyFile();
        m_process.setWorkingDirectory(kSourceDir);
        m_process.setProcessChannelMode(QProcess::SeparateChannels);
        // A file, not a pipe: nobody reads a pipe while a test waits, and a
        // full one would block the emulator.
        m_process.setStandardErrorFile(m_logDir.filePath(QStringLiteral("robotd.log")));
        m_process.start(QStringLiteral(LOCO_ROBOTD), arguments);
        if (!m_process.waitForStarted(10000))
            return false;
        QByteArray line;
        for (int i = 0; i < 100 && !line.contains('\n'); ++i) {
            m_process.waitForReadyRead(100);
            line += m_process.readAllStandardOutput();
        }
        const QString text = QString::fromUtf8(line).trimmed();
        if (!text.startsWith(QLatin1String("listening "))) {
            ADD_FAILURE() << "loco-robotd said '" << text.toStdString() << "', stderr " << log().toStdString();
            return false;
        }
        const QStringList words = text.split(QLatin1Char(' '), Qt::SkipEmptyParts);
        m_url = words.value(1);
        const int pose = int(words.indexOf(QStringLiteral("pose")));
        m_poseUrl = pose > 0 ? words.value(pose + 1) : QString();
        return true;
    }
    ~Robotd()
    {
        m_process.kill();
        m_process.waitForFinished(5000);
    }
    const QString &url() const { return m_url; }
    // For a test that freezes the robot process (SIGSTOP) as a busy machine would.
    qint64 pid() const { return m_process.processId(); }
    // Its tracker's URL (docs/pose-source.md); empty without one.
    const QString &poseUrl() const { return m_poseUrl; }
    // The key file a paired robot uses (made by loco-robotd on first start).
    QString keyFile() const { return m_logDir.filePath(QStringLiteral("robot.key")); }
    // Starts it with a key and pairs this process's loco with it (over `pairUrl`, default its own URL).
    bool startPaired(QStringList arguments, const QString &pairUrl = QString())
    {
        arguments << QStringLiteral("--key-file") << keyFile();
        if (!start(arguments))
            return false;
        return pair(pairUrl.isEmpty() ? m_url : pairUrl);
    }
    bool pair(const QString &url) const
    {
        QFile key(keyFile());
        if (!key.open(QIODevice::ReadOnly))
            return false;
        const LocoRun r = runLoco({QStringLiteral("pair"), url, QStringLiteral("--code"),
                                   QString::fromLatin1(key.readLine()).trimmed()});
        if (r.exitCode != 0)
            ADD_FAILURE() << "loco pair: " << r.err.toStdString();
        return r.exitCode == 0;
    }
    QString log() const
    {
        QFile f(m_logDir.filePath(QStringLiteral("robotd.log")));
        return f.open(QIODevice::ReadOnly) ? QString::fromUtf8(f.readAll()) : QString();
    }

private:
    QTemporaryDir m_logDir;
    QProcess m_process;
    QString m_url;
    QString m_poseUrl;
};

// robot-info --json as an object (empty when it fails).
inline QJsonObject robotInfo(const QString &url)
{
    const LocoRun r = runLoco({QStringLiteral("robot-info"), QStringLiteral("--to"), url, QStringLiteral("--json")});
    if (r.exitCode != 0)
        return {};
    return QJsonDocument::fromJson(r.out.toUtf8()).object();
}

inline QString sha256File(const QString &path)
{
    QFile f(path);
    if (!f.open(QIODevice::ReadOnly))
        return {};
    return QString::fromLatin1(QCryptographicHash::hash(f.readAll(), QCryptographicHash::Sha256).toHex());
}

} // namespace loco::hwtest
