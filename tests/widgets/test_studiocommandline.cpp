// SPDX-License-Identifier: GPL-3.0-or-later
// Issue 24, item 12: `locostudio --measure-performance 5` without a file
// exited 2 printing nothing. Through the real binary: without a file it
// measures the robot the studio opens by default (snake5); bad seconds or a
// broken robot file are a message on stderr (FILE:LINE:COL for the file)
// and exit status 2, never a dialog nobody answers.
#include <QDir>
#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QTemporaryDir>
#include <QTest>

namespace {

struct Run
{
    bool finished = false;
    int exitCode = -1;
    QByteArray out;
    QByteArray err;
};

// The studio offscreen, with settings and data folders of its own.
Run studio(const QStringList &arguments, const QTemporaryDir &home)
{
    QProcess process;
    QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
    env.insert(QStringLiteral("QT_QPA_PLATFORM"), QStringLiteral("offscreen"));
    env.insert(QStringLiteral("XDG_CONFIG_HOME"), home.filePath(QStringLiteral("config")));
    env.insert(QStringLiteral("XDG_DATA_HOME"), home.filePath(QStringLiteral("data")));
    const QString runtime = home.filePath(QStringLiteral("runtime")); // so that Qt has nothing to say on stderr
    QDir().mkpath(runtime);
    QFile::setPermissions(runtime, QFileDevice::ReadOwner | QFileDevice::WriteOwner | QFileDevice::ExeOwner);
    env.insert(QStringLiteral("XDG_RUNTIME_DIR"), runtime);
    env.insert(QStringLiteral("LC_ALL"), QStringLiteral("C.UTF-8"));
    process.setProcessEnvironment(env);
    process.setWorkingDirectory(QStringLiteral(LOCO_SOURCE_DIR));
    process.start(QStringLiteral(LOCOSTUDIO_BIN), arguments);
    Run run;
    if (!process.waitForStarted(30000))
        return run;
    // A bound for a hung studio, not a speed requirement.
    run.finished = process.waitForFinished(240000);
    if (!run.finished) {
        process.kill();
        process.waitForFinished(5000);
    }
    run.exitCode = process.exitStatus() == QProcess::NormalExit ? process.exitCode() : -1;
    run.out = process.readAllStandardOutput();
    run.err = process.readAllStandardError();
    return run;
}

} // namespace

class TestStudioCommandLine : public QObject
{
    Q_OBJECT

private Q_SLOTS:
    void initTestCase() { QVERIFY(m_home.isValid()); }

    void measuresTheDefaultRobotWithoutAFile()
    {
        const Run run = studio({QStringLiteral("--measure-performance"), QStringLiteral("1")}, m_home);
        QVERIFY(run.finished);
        QVERIFY2(run.exitCode == 0, run.err.constData());
        QJsonParseError error;
        const QJsonObject result = QJsonDocument::fromJson(run.out, &error).object();
        QVERIFY2(error.error == QJsonParseError::NoError, run.out.constData());
        QCOMPARE(result.value(QStringLiteral("module_trails")).toInt(), 5); // snake5's five modules
        QCOMPARE(result.value(QStringLiteral("phases")).toArray().size(), 2);
    }

    void badSecondsAreAUsageError()
    {
        for (const char *seconds : {"abc", "0", "-3"}) {
            const Run run = studio({QStringLiteral("--measure-performance"), QLatin1String(seconds)}, m_home);
            QVERIFY(run.finished);
            QCOMPARE(run.exitCode, 2);
            QVERIFY2(run.err.contains("--measure-performance needs a positive number of seconds"), run.err.constData());
            QVERIFY2(run.err.contains("usage: locostudio --measure-performance S"), run.err.constData());
            QVERIFY(run.out.isEmpty());
        }
    }

    void aBrokenRobotFileIsNamedWithItsLineAndColumn()
    {
        const QString path = m_home.filePath(QStringLiteral("broken.grid"));
        QFile file(path);
        QVERIFY(file.open(QIODevice::WriteOnly));
        file.write("name: broken\n>>x\n");
        file.close();
        const Run run = studio({QStringLiteral("--measure-performance"), QStringLiteral("1"), path}, m_home);
        QVERIFY(run.finished);
        QCOMPARE(run.exitCode, 2);
        QVERIFY2(run.err.startsWith((path + QStringLiteral(":2:3: ")).toUtf8()), run.err.constData());
        const Run notARobot = studio({QStringLiteral("--measure-performance"), QStringLiteral("1"), QStringLiteral("README.md")},
                                     m_home);
        QCOMPARE(notARobot.exitCode, 2);
        QVERIFY2(notARobot.err.contains("measures a robot (.grid) or a project (.locoproj)"), notARobot.err.constData());
        // A broken project is refused the same way, naming its file.
        const QString projectPath = m_home.filePath(QStringLiteral("broken.locoproj"));
        QFile project(projectPath);
        QVERIFY(project.open(QIODevice::WriteOnly));
        project.write("{\"format\": \"locostudio-project\",\n \"version\": ");
        project.close();
        const Run brokenProject = studio({QStringLiteral("--measure-performance"), QStringLiteral("1"), projectPath}, m_home);
        QCOMPARE(brokenProject.exitCode, 2);
        QVERIFY2(brokenProject.err.startsWith(projectPath.toUtf8() + ':'), brokenProject.err.constData());
    }

private:
    QTemporaryDir m_home;
};

QTEST_GUILESS_MAIN(TestStudioCommandLine)
#include "test_studiocommandline.moc"
