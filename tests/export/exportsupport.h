// SPDX-License-Identifier: GPL-3.0-or-later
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

#include "../support/boundedprocess.h"

#include <gtest/gtest.h>

#include <string>

namespace loco::exporttest {

inline const QString kSourceDir = QStringLiteral(LOCO_SOURCE_DIR);

using Run = testsupport::ProcessRun;

inline Run run(const QString &program, const QStringList &arguments, const QString &workingDirectory = QString())
{
    return testsupport::runBounded(program, arguments, 60000, workingDirectory);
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
