// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Runs the real `loco` binary for the CLI tests.
#include <QDir>
#include <QFile>
#include <QProcess>
#include <QTemporaryDir>

#include "../support/boundedprocess.h"

#include <gtest/gtest.h>

#include <ostream>

QT_BEGIN_NAMESPACE
inline void PrintTo(const QString &s, std::ostream *os)
{
    *os << '"' << s.toStdString() << '"';
}
QT_END_NAMESPACE

namespace loco::clitest {

inline const QString kSourceDir = QStringLiteral(LOCO_SOURCE_DIR);
inline const QString kExpected =
    QStringLiteral("; expected a module (> < ^ v E W N S), '.' or ' ' for an empty cell, or '#'");
inline const QString kSnake5Hash = QStringLiteral("cfb36c8e516f2e0438e4d8a46387dd4243246368dab04c4b7c7dcf602cfc390b");

struct Result
{
    int exitCode = -1;
    QString out;
    QString err;
};

inline Result loco(const QStringList &arguments)
{
    const testsupport::ProcessRun run = testsupport::runBounded(QStringLiteral(LOCO_BIN), arguments, 30000, kSourceDir);
    EXPECT_TRUE(run.exitedNormally) << arguments.join(QLatin1Char(' ')).toStdString();
    return {run.exitCode, QString::fromUtf8(run.out), QString::fromUtf8(run.err)};
}

inline QStringList lines(const QString &text)
{
    QStringList result = text.split(QLatin1Char('\n'));
    if (!result.isEmpty() && result.back().isEmpty())
        result.removeLast();
    return result;
}

inline QStringList robotFiles()
{
    QStringList files;
    const QStringList names = QDir(kSourceDir + QStringLiteral("/robots"))
                                  .entryList({QStringLiteral("*.grid")}, QDir::Files, QDir::Name);
    for (const QString &name : names)
        files.append(QStringLiteral("robots/") + name);
    return files;
}

inline QString writeTemp(const QTemporaryDir &dir, const QString &name, const QByteArray &bytes)
{
    const QString path = dir.filePath(name);
    QFile file(path);
    if (!file.open(QIODevice::WriteOnly) || file.write(bytes) != bytes.size())
        ADD_FAILURE() << "cannot write " << path.toStdString();
    return path;
}

} // namespace loco::clitest
