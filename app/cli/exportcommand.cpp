// SPDX-License-Identifier: GPL-3.0-or-later
#include "exportcommand.h"

#include "clisupport.h"
#include "exitcode.h"
#include "export/cfirmwarewriter.h"
#include "export/mjcfwriter.h"
#include "export/urdfwriter.h"
#include "gait/gait.h"

#include <QCommandLineParser>
#include <QFileInfo>

#include <cstdio>

namespace loco::cli {

namespace {

int emit(const QCommandLineParser &parser, const std::string &text)
{
    if (!parser.isSet(QStringLiteral("out"))) {
        if (std::fwrite(text.data(), 1, text.size(), stdout) != text.size() || std::fflush(stdout) != 0) {
            std::fputs("loco export: cannot write to stdout\n", stderr);
            return RuntimeFailure;
        }
        return Success;
    }
    const QString path = parser.value(QStringLiteral("out"));
    if (!writeTextFile(path, text)) {
        std::fprintf(stderr, "%s: cannot write the file\n", qPrintable(path));
        return RuntimeFailure;
    }
    return Success;
}

// `format` names the verb in the usage message: urdf or mjcf.
int exportOrganism(const QCommandLineParser &parser, const QString &verb, const QString &format,
                   std::string (*write)(const Organism &, const SimConfig &))
{
    const QStringList positional = parser.positionalArguments();
    if (positional.size() != 2 || parser.isSet(QStringLiteral("robot"))) {
        printUsageError(verb, QStringLiteral("usage: loco export %1 ROBOT [--out FILE]").arg(format));
        return BadInput;
    }
    const auto organism = loadOrganism(positional.at(1));
    if (!organism)
        return BadInput;
    return emit(parser, write(*organism, SimConfig{}));
}

int exportC(const QCommandLineParser &parser, const QString &verb)
{
    const QStringList positional = parser.positionalArguments();
    if (positional.size() != 2) {
        printUsageError(verb, QStringLiteral("usage: loco export c GAIT [--robot ROBOT] [--out FILE]"));
        return BadInput;
    }
    const std::string gaitPath = positional.at(1).toStdString();
    const auto gait = loadGaitFile(gaitPath);
    if (!gait) {
        printError(gait.error());
        return BadInput;
    }
    if (parser.isSet(QStringLiteral("robot"))) {
        const auto organism = loadOrganism(parser.value(QStringLiteral("robot")));
        if (!organism)
            return BadInput;
        if (auto matches = checkGaitMatches(*gait, *organism, gaitPath); !matches) {
            printError(matches.error());
            return BadInput;
        }
    }
    // The file name only: the output records where the gait came from
    // without naming the directories of the machine that made it.
    const std::string origin = QFileInfo(positional.at(1)).fileName().toStdString();
    auto source = gaitToC(*gait, origin);
    if (!source) {
        Error error = source.error();
        error.file = gaitPath;
        printError(error);
        return BadInput;
    }
    return emit(parser, *source);
}

} // namespace

int runExport(const QStringList &arguments)
{
    const QString verb = QStringLiteral("export");
    QCommandLineParser parser;
    parser.setApplicationDescription(QStringLiteral(
        "Export to other tools (docs/export.md).\n"
        "  urdf ROBOT   the organism as URDF: one link per module half, a revolute joint per\n"
        "               hinge, fixed joints for docks (for ROS tools, Gazebo; MuJoCo fixes it in place)\n"
        "  mjcf ROBOT   the organism as a MuJoCo model that walks: a free root on a ground plane,\n"
        "               a position servo per hinge with the simulator's gain, torque, friction, dt\n"
        "  c GAIT       the gait's CPG as one self-contained C99 file for module firmware"));
    parser.addPositionalArgument(QStringLiteral("format"), QStringLiteral("urdf, mjcf or c."),
                                 QStringLiteral("urdf|mjcf|c"));
    parser.addPositionalArgument(QStringLiteral("input"), QStringLiteral("Robot file (urdf, mjcf) or gait file (c)."),
                                 QStringLiteral("ROBOT|GAIT"));
    parser.addOption({QStringLiteral("robot"),
                      QStringLiteral("For 'c': refuse the gait unless it was made for this robot."),
                      QStringLiteral("ROBOT")});
    parser.addOption({{QStringLiteral("o"), QStringLiteral("out")}, QStringLiteral("Write to FILE instead of stdout."),
                      QStringLiteral("FILE")});
    if (auto stop = parseVerbArguments(parser, arguments, verb))
        return *stop;
    const QStringList positional = parser.positionalArguments();
    const QString format = positional.isEmpty() ? QString() : positional.front();
    if (format == QLatin1String("urdf"))
        return exportOrganism(parser, verb, format, &organismToUrdf);
    if (format == QLatin1String("mjcf"))
        return exportOrganism(parser, verb, format, &organismToMjcf);
    if (format == QLatin1String("c"))
        return exportC(parser, verb);
    printUsageError(verb, QStringLiteral("usage: loco export urdf|mjcf ROBOT [--out FILE] | loco export c GAIT "
                                         "[--robot ROBOT] [--out FILE]"));
    return BadInput;
}

} // namespace loco::cli
