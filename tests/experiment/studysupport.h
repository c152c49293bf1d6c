// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Runs the real `loco` binary on study specs and compares study directories
// the way a user would: every result, ignoring wall-clock times.
#include <QDir>
#include <QFile>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QProcessEnvironment>
#include <QStringList>
#include <QTemporaryDir>

#include "../support/boundedprocess.h"

#include <gtest/gtest.h>

namespace loco::studytest {

inline const QString kSourceDir = QStringLiteral(LOCO_SOURCE_DIR);

struct Result
{
    int exitCode = -1;
    QString out;
    QString err;
};

// loco may draw the report's figures: Qt's offscreen platform, no display needed.
inline QProcessEnvironment testEnvironment()
{
    QProcessEnvironment environment = QProcessEnvironment::systemEnvironment();
    environment.insert(QStringLiteral("QT_QPA_PLATFORM"), QStringLiteral("offscreen"));
    return environment;
}

inline Result runProgram(const QString &program, const QStringList &arguments, int timeoutMs = 240000)
{
    const testsupport::ProcessRun run = testsupport::runBounded(program, arguments, timeoutMs, kSourceDir, testEnvironment());
    return {run.exitedNormally ? run.exitCode : -1, QString::fromUtf8(run.out), QString::fromUtf8(run.err)};
}

inline Result loco(const QStringList &arguments)
{
    return runProgram(QStringLiteral(LOCO_BIN), arguments);
}

inline QByteArray readAll(const QString &path)
{
    QFile file(path);
    if (!file.open(QIODevice::ReadOnly))
        return {};
    return file.readAll();
}

inline QString writeFile(const QString &path, const QByteArray &bytes)
{
    QFile file(path);
    if (!file.open(QIODevice::WriteOnly) || file.write(bytes) != bytes.size())
        ADD_FAILURE() << "cannot write " << path.toStdString();
    return path;
}

inline QJsonObject readJson(const QString &path)
{
    return QJsonDocument::fromJson(readAll(path)).object();
}

// A CSV without the columns that measure wall-clock time.
inline QStringList withoutTimes(const QByteArray &csv)
{
    QStringList lines = QString::fromUtf8(csv).split(QLatin1Char('\n'), Qt::SkipEmptyParts);
    if (lines.isEmpty())
        return lines;
    const QStringList header = lines.front().split(QLatin1Char(','));
    QList<int> drop;
    for (int i = 0; i < header.size(); ++i) {
        if (header[i].contains(QLatin1String("seconds")) && header[i] != QLatin1String("seconds"))
            drop.prepend(i);
    }
    for (QString &line : lines) {
        QStringList cells = line.split(QLatin1Char(','));
        for (int i : drop)
            cells.removeAt(i);
        line = cells.join(QLatin1Char(','));
    }
    return lines;
}

inline QStringList runIds(const QString &study)
{
    return QDir(study + QStringLiteral("/runs")).entryList(QDir::Dirs | QDir::NoDotAndDotDot, QDir::Name);
}

// Every result of two studies is the same: runs.csv, and each run's run.json,
// history.csv, best.json and failures.csv, wall-clock times aside.
inline void expectSameResults(const QString &a, const QString &b)
{
    EXPECT_EQ(withoutTimes(readAll(a + QStringLiteral("/runs.csv"))), withoutTimes(readAll(b + QStringLiteral("/runs.csv"))));
    const QStringList ids = runIds(a);
    EXPECT_EQ(ids, runIds(b));
    for (const QString &id : ids) {
        const QString ra = a + QStringLiteral("/runs/") + id, rb = b + QStringLiteral("/runs/") + id;
        QJsonObject ja = readJson(ra + QStringLiteral("/run.json")), jb = readJson(rb + QStringLiteral("/run.json"));
        EXPECT_FALSE(ja.isEmpty()) << id.toStdString();
        ja.remove(QStringLiteral("wall_seconds"));
        jb.remove(QStringLiteral("wall_seconds"));
        EXPECT_EQ(ja, jb) << id.toStdString();
        EXPECT_EQ(withoutTimes(readAll(ra + QStringLiteral("/history.csv"))),
                  withoutTimes(readAll(rb + QStringLiteral("/history.csv"))))
            << id.toStdString();
        EXPECT_EQ(readAll(ra + QStringLiteral("/best.json")), readAll(rb + QStringLiteral("/best.json"))) << id.toStdString();
        EXPECT_EQ(readAll(ra + QStringLiteral("/failures.csv")), readAll(rb + QStringLiteral("/failures.csv")))
            << id.toStdString();
    }
}

// A small study for the tests: two robots, PSO and FE-PSO with two r_min, two repeats.
inline QByteArray smallSpec(const QString &name = QStringLiteral("small"), int iterations = 3)
{
    return QStringLiteral(R"({
  "name": "%1",
  "kind": "sweep",
  "base_seed": 7,
  "repeats": 2,
  "robots": ["%2/robots/snake3.grid", "%2/robots/snake4.grid"],
  "cpgs": ["sine"],
  "methods": ["fe-pso"],
  "budget": {"iterations": %3},
  "seconds": 1,
  "settings": {"r_min": [1, 0.8]},
  "baseline": {"r_min": 1}
}
)")
        .arg(name, kSourceDir)
        .arg(iterations)
        .toUtf8();
}

} // namespace loco::studytest
