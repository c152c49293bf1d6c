// SPDX-License-Identifier: GPL-3.0-or-later
// Every option of loco (every verb), loco-robotd and locostudio that reads a
// file, through the real binaries and core's one bounded reader: a FIFO with
// valid content is read to its end and the command works; a directory, a
// file over the limit and a missing file are refused with exit status 2 and
// a message naming the file and what was wrong; nothing crashes or hangs. A
// pipe that never ends and /dev/zero are refused once past the limit.
#include "boundedfile.h"

#include "../hardware/robotdrunner.h"
#include "../support/boundedprocess.h"
#include "../support/fifowriter.h"

#include <QDir>
#include <QDirIterator>
#include <QFile>
#include <QProcessEnvironment>
#include <QTemporaryDir>

#include <gtest/gtest.h>

#include <cctype>
#include <functional>
#include <memory>
#include <ostream>

namespace loco {
namespace {

using hwtest::kSourceDir;
using testsupport::FifoWriter;

enum class Program { Loco, Robotd, Studio };

// One file-taking option: how to run it with the file at `path`, what the
// file holds when it is right, and the kind the reader names in messages.
struct FileOption
{
    const char *name;    // as the test's name shows it
    Program program;
    const char *suffix;  // the file's name ends so ("x.grid"): some programs choose by it
    FileKind kind;
    std::function<QStringList(const QString &path)> arguments;
    std::function<QByteArray()> content;
    bool missingIsMade = false; // loco-robotd's --key-file: a missing key is made, as documented
    const char *fileName = nullptr; // the file has this name in a copy of the study (the report's study.json)
};

QProcessEnvironment environment();
QString robotPath(const char *name);
QByteArray studySpec();

// What the cases share, made by the real programs when a case first needs
// it (ctest runs every case in a process of its own).
class Shared
{
public:
    QString inTmp(const char *name) const { return m_dir.filePath(QLatin1String(name)); }
    const QString &gait() // a snake3 wave
    {
        if (m_gait.isEmpty() && run({QStringLiteral("gait"), QStringLiteral("wave"), robotPath("snake3"),
                                     QStringLiteral("--no-score"), QStringLiteral("--out"), inTmp("wave.json")}))
            m_gait = inTmp("wave.json");
        return m_gait;
    }
    const QString &checkpoint() // one cmaes iteration on snake3, seed 3
    {
        if (m_checkpoint.isEmpty()
            && run({QStringLiteral("optimize"), robotPath("snake3"), QStringLiteral("--iterations"), QStringLiteral("1"),
                    QStringLiteral("--seconds"), QStringLiteral("0.2"), QStringLiteral("--seed"), QStringLiteral("3"),
                    QStringLiteral("--threads"), QStringLiteral("1"), QStringLiteral("--checkpoint"),
                    inTmp("checkpoint.json")}))
            m_checkpoint = inTmp("checkpoint.json");
        return m_checkpoint;
    }
    const QString &study() // a finished one-run study
    {
        if (m_study.isEmpty()) {
            QFile spec(inTmp("spec.json"));
            if (spec.open(QIODevice::WriteOnly) && spec.write(studySpec()) > 0) {
                spec.close();
                if (run({QStringLiteral("experiment"), inTmp("spec.json"), QStringLiteral("--out"), inTmp("study")}))
                    m_study = inTmp("study");
            }
        }
        return m_study;
    }
    const QString &oneRobot() // a folder with snake3.grid only
    {
        if (m_oneRobot.isEmpty() && QDir().mkpath(inTmp("one-robot"))
            && QFile::copy(robotPath("snake3"), inTmp("one-robot") + QStringLiteral("/snake3.grid")))
            m_oneRobot = inTmp("one-robot");
        return m_oneRobot;
    }
    QString robotdUrl() // an unpaired robot emulator on loopback, to push to and run trials on
    {
        if (!m_robotd) {
            m_robotd = std::make_unique<hwtest::Robotd>();
            EXPECT_TRUE(m_robotd->start({QStringLiteral("--robot"), robotPath("snake3"), QStringLiteral("--listen"),
                                         QStringLiteral("tcp://127.0.0.1:0"), QStringLiteral("--tracker"),
                                         QStringLiteral("--allow-reset")}));
        }
        return m_robotd->url();
    }
    QString robotdPoseUrl() // its tracker
    {
        robotdUrl();
        return m_robotd->poseUrl();
    }

private:
    static bool run(const QStringList &arguments)
    {
        const testsupport::ProcessRun r =
            testsupport::runBounded(QStringLiteral(LOCO_BIN), arguments, 120000, kSourceDir, environment());
        EXPECT_EQ(r.exitCode, 0) << arguments.join(QLatin1Char(' ')).toStdString() << ": " << r.err.toStdString();
        return r.exitCode == 0;
    }

    QTemporaryDir m_dir;
    QString m_gait, m_checkpoint, m_study, m_oneRobot;
    std::unique_ptr<hwtest::Robotd> m_robotd;
};

Shared *shared = nullptr;

QProcessEnvironment environment()
{
    QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
    env.insert(QStringLiteral("QT_QPA_PLATFORM"), QStringLiteral("offscreen"));
    env.insert(QStringLiteral("LC_ALL"), QStringLiteral("C.UTF-8"));
    return env;
}

QString programPath(Program p)
{
    switch (p) {
    case Program::Loco: return QStringLiteral(LOCO_BIN);
    case Program::Robotd: return QStringLiteral(LOCO_ROBOTD);
    case Program::Studio: return QStringLiteral(LOCOSTUDIO);
    }
    return {};
}

QByteArray fileBytes(const QString &path)
{
    QFile file(path);
    return file.open(QIODevice::ReadOnly) ? file.readAll() : QByteArray();
}

QByteArray robot(const char *name)
{
    return fileBytes(kSourceDir + QStringLiteral("/robots/") + QLatin1String(name) + QStringLiteral(".grid"));
}

QString robotPath(const char *name)
{
    return kSourceDir + QStringLiteral("/robots/") + QLatin1String(name) + QStringLiteral(".grid");
}

// A one-run study, small enough for a test.
QByteArray studySpec()
{
    return R"({"name": "fifo", "kind": "comparison", "robots": ["snake3"], "cpgs": ["sine"],
               "methods": ["cmaes"], "budget": {"iterations": 1}, "seconds": 0.2})";
}

// A project as the studio saves it: a three-module snake, no gaits yet.
QByteArray smallProject()
{
    return R"({"format": "locostudio-project", "version": 1,
               "organism": {"name": "line", "description": "", "cells": [[0, 0, ">"], [0, 1, ">"], [0, 2, ">"]]},
               "failures": "", "gaits": [], "current_gait": -1, "optimizer_settings": {}, "runs": []})";
}

// A run of one program: its exit, and for loco-robotd whether it started to
// listen (it serves until killed).
struct Outcome
{
    bool exitedNormally = false;
    int exitCode = -1;
    bool listening = false;
    QString err;
};

Outcome run(const FileOption &option, const QString &path)
{
    const QStringList arguments = option.arguments(path);
    if (option.program != Program::Robotd) {
        const testsupport::ProcessRun r =
            testsupport::runBounded(programPath(option.program), arguments, 120000, kSourceDir, environment());
        return {r.exitedNormally, r.exitCode, false, QString::fromUtf8(r.err)};
    }
    QTemporaryDir logs;
    QProcess robotd;
    robotd.setWorkingDirectory(kSourceDir);
    robotd.setProcessEnvironment(environment());
    robotd.setStandardErrorFile(logs.filePath(QStringLiteral("err")));
    robotd.start(programPath(option.program), arguments);
    Outcome outcome;
    if (!robotd.waitForStarted(10000))
        return outcome;
    QByteArray out;
    for (int i = 0; i < 300 && !out.contains("listening ") && robotd.state() == QProcess::Running; ++i) {
        robotd.waitForReadyRead(50);
        out += robotd.readAllStandardOutput();
    }
    outcome.listening = out.contains("listening ");
    if (outcome.listening) {
        // It started to serve: it would run until stopped, so stop it.
        robotd.kill();
        robotd.waitForFinished(15000);
        outcome.exitedNormally = true;
        outcome.exitCode = 0;
    } else {
        if (robotd.state() != QProcess::NotRunning && !robotd.waitForFinished(15000)) {
            ADD_FAILURE() << "loco-robotd did not finish";
            robotd.kill();
            robotd.waitForFinished(5000);
        }
        outcome.exitedNormally = robotd.exitStatus() == QProcess::NormalExit;
        outcome.exitCode = robotd.exitCode();
    }
    outcome.err = QString::fromUtf8(fileBytes(logs.filePath(QStringLiteral("err"))));
    return outcome;
}

const std::vector<FileOption> &options()
{
    const auto grid = [](const char *name) { return [name] { return robot(name); }; };
    const auto gait = [] { return fileBytes(shared->gait()); };
    const auto physics = [] { return QByteArray(R"({"friction": 0.9})"); };
    const QString snake3 = robotPath("snake3");
    const auto inTmp = [](const char *name) { return shared->inTmp(name); };
    static const std::vector<FileOption> table{
        {"loco validate FILE", Program::Loco, ".grid", files::kRobot,
         [](const QString &p) { return QStringList{QStringLiteral("validate"), p}; }, grid("snake3")},
        {"loco info FILE", Program::Loco, ".grid", files::kRobot,
         [](const QString &p) { return QStringList{QStringLiteral("info"), p}; }, grid("cross")},
        {"loco gait wave ROBOT", Program::Loco, ".grid", files::kRobot,
         [](const QString &p) { return QStringList{QStringLiteral("gait"), QStringLiteral("wave"), p, QStringLiteral("--no-score")}; },
         grid("snake5")},
        {"loco simulate ROBOT", Program::Loco, ".grid", files::kRobot,
         [](const QString &p) {
             return QStringList{QStringLiteral("simulate"), p, QStringLiteral("--gait"), shared->gait(),
                                QStringLiteral("--seconds"), QStringLiteral("0.2")};
         },
         grid("snake3")},
        {"loco simulate --gait", Program::Loco, ".json", files::kGait,
         [snake3](const QString &p) {
             return QStringList{QStringLiteral("simulate"), snake3, QStringLiteral("--gait"), p, QStringLiteral("--seconds"),
                                QStringLiteral("0.2")};
         },
         gait},
        {"loco simulate --sim-config", Program::Loco, ".json", files::kSimConfig,
         [snake3](const QString &p) {
             return QStringList{QStringLiteral("simulate"), snake3, QStringLiteral("--gait"), shared->gait(),
                                QStringLiteral("--seconds"), QStringLiteral("0.2"), QStringLiteral("--sim-config"), p};
         },
         physics},
        {"loco optimize ROBOT", Program::Loco, ".grid", files::kRobot,
         [](const QString &p) {
             return QStringList{QStringLiteral("optimize"), p, QStringLiteral("--iterations"), QStringLiteral("1"),
                                QStringLiteral("--seconds"), QStringLiteral("0.2"), QStringLiteral("--threads"), QStringLiteral("1")};
         },
         grid("snake3")},
        {"loco optimize --sim-config", Program::Loco, ".json", files::kSimConfig,
         [snake3](const QString &p) {
             return QStringList{QStringLiteral("optimize"), snake3, QStringLiteral("--iterations"), QStringLiteral("1"),
                                QStringLiteral("--seconds"), QStringLiteral("0.2"), QStringLiteral("--threads"),
                                QStringLiteral("1"), QStringLiteral("--sim-config"), p};
         },
         physics},
        {"loco optimize --failures scenarios:FILE", Program::Loco, ".json", files::kScenarios,
         [snake3](const QString &p) {
             return QStringList{QStringLiteral("optimize"), snake3, QStringLiteral("--iterations"), QStringLiteral("1"),
                                QStringLiteral("--seconds"), QStringLiteral("0.2"), QStringLiteral("--threads"),
                                QStringLiteral("1"), QStringLiteral("--failures"), QStringLiteral("scenarios:") + p};
         },
         [] { return QByteArray(R"(["", "3:stuck=0"])"); }},
        {"loco optimize --resume", Program::Loco, ".json", files::kCheckpoint,
         [snake3, inTmp](const QString &p) {
             return QStringList{QStringLiteral("optimize"), snake3, QStringLiteral("--iterations"), QStringLiteral("2"),
                                QStringLiteral("--seconds"), QStringLiteral("0.2"), QStringLiteral("--seed"),
                                QStringLiteral("3"), QStringLiteral("--threads"), QStringLiteral("1"),
                                QStringLiteral("--resume"), p, QStringLiteral("--checkpoint"), inTmp("resumed.json")};
         },
         [] { return fileBytes(shared->checkpoint()); }},
        {"loco failures ROBOT", Program::Loco, ".grid", files::kRobot,
         [](const QString &p) {
             return QStringList{QStringLiteral("failures"), p, QStringLiteral("--gait"), shared->gait(),
                                QStringLiteral("--seconds"), QStringLiteral("0.2"), QStringLiteral("--threads"), QStringLiteral("1")};
         },
         grid("snake3")},
        {"loco failures --gait", Program::Loco, ".json", files::kGait,
         [snake3](const QString &p) {
             return QStringList{QStringLiteral("failures"), snake3, QStringLiteral("--gait"), p,
                                QStringLiteral("--seconds"), QStringLiteral("0.2"), QStringLiteral("--threads"), QStringLiteral("1")};
         },
         gait},
        {"loco render ROBOT", Program::Loco, ".grid", files::kRobot,
         [inTmp](const QString &p) {
             return QStringList{QStringLiteral("render"), p, QStringLiteral("--gait"), shared->gait(),
                                QStringLiteral("--seconds"), QStringLiteral("0.1"), QStringLiteral("--width"),
                                QStringLiteral("64"), QStringLiteral("--height"), QStringLiteral("48"),
                                QStringLiteral("--out"), inTmp("frames")};
         },
         grid("snake3")},
        {"loco render --gait", Program::Loco, ".json", files::kGait,
         [snake3, inTmp](const QString &p) {
             return QStringList{QStringLiteral("render"), snake3, QStringLiteral("--gait"), p,
                                QStringLiteral("--seconds"), QStringLiteral("0.1"), QStringLiteral("--width"),
                                QStringLiteral("64"), QStringLiteral("--height"), QStringLiteral("48"),
                                QStringLiteral("--out"), inTmp("frames")};
         },
         gait},
        {"loco export urdf ROBOT", Program::Loco, ".grid", files::kRobot,
         [](const QString &p) { return QStringList{QStringLiteral("export"), QStringLiteral("urdf"), p}; }, grid("cross")},
        {"loco export mjcf ROBOT", Program::Loco, ".grid", files::kRobot,
         [](const QString &p) { return QStringList{QStringLiteral("export"), QStringLiteral("mjcf"), p}; }, grid("cross")},
        {"loco export c GAIT", Program::Loco, ".json", files::kGait,
         [](const QString &p) { return QStringList{QStringLiteral("export"), QStringLiteral("c"), p}; }, gait},
        {"loco export c --robot", Program::Loco, ".grid", files::kRobot,
         [](const QString &p) {
             return QStringList{QStringLiteral("export"), QStringLiteral("c"), shared->gait(), QStringLiteral("--robot"), p};
         },
         grid("snake3")},
        {"loco experiment SPEC", Program::Loco, ".json", files::kExperimentSpec,
         [inTmp](const QString &p) {
             const QString out = inTmp("study-from-fifo");
             QDir(out).removeRecursively(); // every case starts a new study
             return QStringList{QStringLiteral("experiment"), p, QStringLiteral("--out"), out};
         },
         studySpec},
        // The report reads a study folder: its study.json is the file here,
        // in a copy of a finished study.
        {"loco report DIR (study.json)", Program::Loco, ".json", files::kStudyFile,
         [](const QString &p) { return QStringList{QStringLiteral("report"), QFileInfo(p).absolutePath()}; },
         [] { return fileBytes(shared->study() + QStringLiteral("/study.json")); }, false, "study.json"},
        {"loco push GAIT", Program::Loco, ".json", files::kGait,
         [](const QString &p) {
             return QStringList{QStringLiteral("push"), p, QStringLiteral("--to"),
                                shared->robotdUrl()};
         },
         gait},
        {"loco trial GAIT", Program::Loco, ".json", files::kGait,
         [](const QString &p) {
             return QStringList{QStringLiteral("trial"), p, QStringLiteral("--to"), shared->robotdUrl(),
                                QStringLiteral("--pose-from"), shared->robotdPoseUrl(), QStringLiteral("--reset"),
                                QStringLiteral("--seconds"), QStringLiteral("0.5")};
         },
         gait},
        {"loco trial --sim-config", Program::Loco, ".json", files::kSimConfig,
         [](const QString &p) {
             return QStringList{QStringLiteral("trial"), shared->gait(), QStringLiteral("--to"), shared->robotdUrl(),
                                QStringLiteral("--pose-from"), shared->robotdPoseUrl(), QStringLiteral("--reset"),
                                QStringLiteral("--seconds"), QStringLiteral("0.5"), QStringLiteral("--sim-config"), p};
         },
         [] { return QByteArray(R"({"friction": 0.8})"); }},
        {"loco bench sim --sim-config", Program::Loco, ".json", files::kSimConfig,
         [](const QString &p) {
             return QStringList{QStringLiteral("bench"), QStringLiteral("sim"), QStringLiteral("--quick"),
                                QStringLiteral("--robots"), shared->oneRobot(), QStringLiteral("--sim-config"), p};
         },
         [] { return QByteArray(R"({"solver": "quickstep"})"); }},
        {"loco-robotd --robot", Program::Robotd, ".grid", files::kRobot,
         [](const QString &p) {
             return QStringList{QStringLiteral("--robot"), p, QStringLiteral("--listen"), QStringLiteral("tcp://127.0.0.1:0"),
                                QStringLiteral("--no-key")};
         },
         grid("snake3")},
        {"loco-robotd --key-file", Program::Robotd, ".key", files::kLinkKey,
         [snake3](const QString &p) {
             return QStringList{QStringLiteral("--robot"), snake3, QStringLiteral("--listen"),
                                QStringLiteral("tcp://127.0.0.1:0"), QStringLiteral("--key-file"), p};
         },
         [] { return QByteArray(64, '7') + '\n'; }, true},
        {"locostudio FILE (robot)", Program::Studio, ".grid", files::kRobot,
         [](const QString &p) { return QStringList{QStringLiteral("--measure-performance"), QStringLiteral("0.3"), p}; },
         grid("snake3")},
        {"locostudio FILE (project)", Program::Studio, ".locoproj", files::kProject,
         [](const QString &p) { return QStringList{QStringLiteral("--measure-performance"), QStringLiteral("0.3"), p}; },
         smallProject},
    };
    return table;
}

class FileOptions : public testing::TestWithParam<std::size_t>
{
public:
    static void SetUpTestSuite() { shared = new Shared; }
    static void TearDownTestSuite()
    {
        delete shared;
        shared = nullptr;
    }

protected:
    const FileOption &option() const { return options()[GetParam()]; }

    // The file of a case, in a folder of its own: for the report's case a
    // copy of the study's runs, whose study.json the case provides.
    QString caseFile(const QString &stem)
    {
        const QString folder = m_case.path();
        if (!option().fileName)
            return folder + QLatin1Char('/') + stem + QLatin1String(option().suffix);
        const QString runs = shared->study() + QStringLiteral("/runs");
        QDirIterator it(runs, QDir::Files, QDirIterator::Subdirectories);
        while (it.hasNext()) {
            const QString file = it.next();
            const QString to = folder + QStringLiteral("/runs") + file.mid(runs.size());
            EXPECT_TRUE(QDir().mkpath(QFileInfo(to).absolutePath()) && QFile::copy(file, to)) << to.toStdString();
        }
        return folder + QLatin1Char('/') + QLatin1String(option().fileName);
    }

    void expectRefused(const Outcome &outcome, const QString &path, const std::string &message)
    {
        EXPECT_TRUE(outcome.exitedNormally) << option().name << ": crashed or hung";
        EXPECT_FALSE(outcome.listening) << option().name;
        EXPECT_EQ(outcome.exitCode, 2) << option().name << ": " << outcome.err.toStdString();
        EXPECT_TRUE(outcome.err.contains(path)) << option().name << " does not name " << path.toStdString() << ": "
                                                << outcome.err.toStdString();
        EXPECT_TRUE(outcome.err.contains(QString::fromStdString(message)))
            << option().name << ": expected \"" << message << "\" in: " << outcome.err.toStdString();
    }

    QTemporaryDir m_case;
};

TEST_P(FileOptions, AFifoIsReadToItsEnd)
{
    const QString path = caseFile(QStringLiteral("fifo"));
    const QByteArray content = option().content();
    ASSERT_FALSE(content.isEmpty()) << option().name;
    FifoWriter writer(path, content);
    ASSERT_TRUE(writer.made());
    const Outcome outcome = run(option(), path);
    EXPECT_TRUE(outcome.exitedNormally) << option().name;
    if (option().program == Program::Robotd)
        EXPECT_TRUE(outcome.listening) << option().name << ": " << outcome.err.toStdString();
    else
        EXPECT_EQ(outcome.exitCode, 0) << option().name << ": " << outcome.err.toStdString();
    EXPECT_TRUE(writer.opened()) << option().name << " never read the FIFO";
    EXPECT_EQ(writer.written(), content.size()) << option().name << " stopped reading early";
}

TEST_P(FileOptions, ADirectoryIsRefused)
{
    const QString path = caseFile(QStringLiteral("folder"));
    ASSERT_TRUE(QDir().mkpath(path));
    expectRefused(run(option(), path), path, std::string("cannot open: is a directory, expected ") + option().kind.expected);
}

TEST_P(FileOptions, AFileOverTheLimitIsRefusedNamingIt)
{
    const QString path = caseFile(QStringLiteral("huge"));
    QFile file(path);
    ASSERT_TRUE(file.open(QIODevice::WriteOnly));
    ASSERT_TRUE(file.resize(option().kind.limit + 1)); // sparse: costs no disk, and is never read
    file.close();
    expectRefused(run(option(), path), path,
                  "file is larger than the " + fileLimitText(option().kind.limit) + " limit for " + option().kind.plural);
}

TEST_P(FileOptions, AMissingFileIsRefused)
{
    const QString path = caseFile(QStringLiteral("missing"));
    const Outcome outcome = run(option(), path);
    if (option().missingIsMade) { // a robot's first start makes its pairing key
        EXPECT_TRUE(outcome.listening) << option().name << ": " << outcome.err.toStdString();
        EXPECT_TRUE(QFileInfo(path).isFile()) << option().name;
        return;
    }
    expectRefused(outcome, path, "cannot open: no such file");
}

std::string caseName(const testing::TestParamInfo<std::size_t> &info)
{
    std::string name;
    for (const char c : std::string(options()[info.param].name))
        name += std::isalnum(static_cast<unsigned char>(c)) ? c : '_';
    return name;
}

INSTANTIATE_TEST_SUITE_P(EveryOption, FileOptions, testing::Range<std::size_t>(0, options().size()), caseName);

// A pipe that never ends, and /dev/zero, are refused once past the limit:
// the programs neither hang nor fill memory.
TEST(EndlessInput, IsRefusedAtTheLimit)
{
    QTemporaryDir dir;
    struct Case
    {
        QStringList arguments; // %1 is the endless file
        FileKind kind;
    };
    const QString snake3 = robotPath("snake3");
    const Case cases[] = {
        {{QStringLiteral("validate"), QStringLiteral("%1")}, files::kRobot},
        {{QStringLiteral("optimize"), snake3, QStringLiteral("--iterations"), QStringLiteral("1"),
          QStringLiteral("--sim-config"), QStringLiteral("%1")},
         files::kSimConfig},
        {{QStringLiteral("optimize"), snake3, QStringLiteral("--iterations"), QStringLiteral("1"),
          QStringLiteral("--failures"), QStringLiteral("scenarios:%1")},
         files::kScenarios},
    };
    for (const Case &c : cases) {
        for (const bool zero : {false, true}) {
            const QString path = zero ? QStringLiteral("/dev/zero") : dir.filePath(QStringLiteral("endless"));
            std::unique_ptr<FifoWriter> writer;
            if (!zero)
                writer = std::make_unique<FifoWriter>(path, QByteArray(64 * 1024, '['), true);
            QStringList arguments;
            for (const QString &a : c.arguments)
                arguments << QString(a).replace(QStringLiteral("%1"), path);
            const testsupport::ProcessRun r =
                testsupport::runBounded(QStringLiteral(LOCO_BIN), arguments, 120000, kSourceDir, environment());
            const QString err = QString::fromUtf8(r.err);
            EXPECT_TRUE(r.exitedNormally) << arguments.join(QLatin1Char(' ')).toStdString();
            EXPECT_EQ(r.exitCode, 2) << err.toStdString();
            EXPECT_TRUE(err.contains(path)) << err.toStdString();
            EXPECT_TRUE(err.contains(QString::fromStdString("file is larger than the " + fileLimitText(c.kind.limit)
                                                            + " limit for " + c.kind.plural)))
                << err.toStdString();
            if (writer) {
                EXPECT_GT(writer->written(), c.kind.limit);
            }
        }
    }
}

} // namespace
} // namespace loco
