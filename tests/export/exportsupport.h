#pragma once
// Runs the real tools the exports are made for (check_urdf, the C compiler,
// the loco binary) for the export tests.
#include "organism/gridfile.h"
#include "organism/gridparser.h"

#include <QDir>
#include <QFile>
#include <QProcess>
#include <QStandardPaths>
#include <QString>
#include <QStringList>

#include <gtest/gtest.h>

#include <string>

namespace loco::exporttest {

inline const QString kSourceDir = QStringLiteral(LOCO_SOURCE_DIR);

struct Run
{
    bool finished = false;
    int exitCode = -1;
    QByteArray out;
    QByteArray err;
};

// Bounded: a hung tool fails the test instead of hanging ctest.
inline Run run(const QString &program, const QStringList &arguments, const QString &workingDirectory = QString())
{
    QProcess process;
    if (!workingDirectory.isEmpty())
        process.setWorkingDirectory(workingDirectory);
    process.start(program, arguments);
    Run result;
    if (!process.waitForStarted(30000)) {
        ADD_FAILURE() << "cannot start " << program.toStdString() << ": " << process.errorString().toStdString();
        return result;
    }
    if (!process.waitForFinished(60000)) {
        ADD_FAILURE() << program.toStdString() << " did not finish";
        process.kill();
        process.waitForFinished(5000);
        return result;
    }
    result.finished = process.exitStatus() == QProcess::NormalExit;
    result.exitCode = process.exitCode();
    result.out = process.readAllStandardOutput();
    result.err = process.readAllStandardError();
    return result;
}

inline bool writeFile(const QString &path, const std::string &text)
{
    QFile file(path);
    return file.open(QIODevice::WriteOnly)
        && file.write(text.data(), static_cast<qint64>(text.size())) == static_cast<qint64>(text.size());
}

inline QStringList shippedRobots()
{
    QStringList files;
    const QDir dir(kSourceDir + QStringLiteral("/robots"));
    for (const QString &name : dir.entryList({QStringLiteral("*.grid")}, QDir::Files, QDir::Name))
        files.append(dir.filePath(name));
    return files;
}

inline Organism robot(const QString &path)
{
    GridParseResult result = loadGridFile(path.toStdString());
    EXPECT_TRUE(result.ok()) << path.toStdString();
    return result.organism;
}

inline Organism robotFromText(const std::string &text)
{
    GridParseResult result = parseGrid(text, "inline.grid");
    EXPECT_TRUE(result.ok()) << text;
    return result.organism;
}

} // namespace loco::exporttest
