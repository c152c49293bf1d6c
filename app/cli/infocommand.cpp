// SPDX-License-Identifier: GPL-3.0-or-later
#include "infocommand.h"

#include "exitcode.h"
#include "organism/gridfile.h"
#include "organism/parametercounts.h"
#include "qtstring.h"

#include <QCommandLineParser>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>

#include <cstdio>

namespace loco::cli {

namespace {

QJsonObject toJson(const Organism &organism)
{
    QJsonArray modules;
    for (const Module &m : organism.modules()) {
        QJsonArray neighbors;
        QJsonObject sides;
        for (const Neighbor &n : organism.neighbors(m.id)) {
            neighbors.append(n.moduleId);
            sides.insert(qs(directionName(n.side)), n.moduleId);
        }
        modules.append(QJsonObject{
            {QStringLiteral("id"), m.id},
            {QStringLiteral("row"), m.row},
            {QStringLiteral("col"), m.col},
            {QStringLiteral("orientation"), QString(QLatin1Char(orientationChar(m.orientation)))},
            {QStringLiteral("hinge"), qs(kindName(m.orientation.kind))},
            {QStringLiteral("axis"), qs(axisName(hingeAxis(m.orientation)))},
            {QStringLiteral("head"), qs(directionName(m.orientation.head))},
            {QStringLiteral("neighbors"), neighbors},
            {QStringLiteral("neighbor_sides"), sides},
        });
    }
    const ParameterCounts counts = parameterCounts(organism.moduleCount());
    return QJsonObject{
        {QStringLiteral("name"), qs(organism.name())},
        {QStringLiteral("description"), qs(organism.description())},
        {QStringLiteral("hash"), qs(organism.contentHash())},
        {QStringLiteral("rows"), organism.rows()},
        {QStringLiteral("columns"), organism.columns()},
        {QStringLiteral("modules"), modules},
        {QStringLiteral("parameter_counts"),
         QJsonObject{{QStringLiteral("sine"), counts.sine},
                     {QStringLiteral("nonlinear"), counts.nonlinear},
                     {QStringLiteral("fb_nonlinear"), counts.fbNonlinear}}},
    };
}

void printTable(const Organism &organism)
{
    std::printf("%s\n", organism.name().c_str());
    if (!organism.description().empty())
        std::printf("%s\n", organism.description().c_str());
    std::printf("hash: %s\n", organism.contentHash().c_str());
    std::printf("%d modules in %d x %d cells\n\n", organism.moduleCount(), organism.rows(),
                organism.columns());
    std::printf("%4s %4s %4s  %-6s %-5s %-4s  %s\n", "id", "row", "col", "orient", "hinge", "axis",
                "docked neighbours");
    for (const Module &m : organism.modules()) {
        std::string neighbours;
        for (const Neighbor &n : organism.neighbors(m.id)) {
            if (!neighbours.empty())
                neighbours += ", ";
            neighbours += std::to_string(n.moduleId) + " (" + std::string(directionName(n.side)) + ")";
        }
        std::printf("%4d %4d %4d  %-6c %-5s %-4s  %s\n", m.id, m.row, m.col, orientationChar(m.orientation),
                    std::string(kindName(m.orientation.kind)).c_str(),
                    std::string(axisName(hingeAxis(m.orientation))).c_str(), neighbours.c_str());
    }
    const ParameterCounts counts = parameterCounts(organism.moduleCount());
    std::printf("\nCPG parameters: sine %d (3m), nonlinear and nonlinear-2s %d (2m^2+m), fb-nonlinear %d (m^2+2m)\n",
                counts.sine, counts.nonlinear, counts.fbNonlinear);
}

} // namespace

int runInfo(const QStringList &arguments)
{
    QCommandLineParser parser;
    parser.setApplicationDescription(QStringLiteral("Show a robot's modules and CPG parameter counts."));
    parser.addHelpOption();
    parser.addOption({QStringLiteral("json"), QStringLiteral("Print a JSON object instead of a table.")});
    parser.addPositionalArgument(QStringLiteral("file"), QStringLiteral("Robot file (.grid)."),
                                 QStringLiteral("FILE"));
    if (!parser.parse(arguments)) {
        std::fprintf(stderr, "loco info: %s\n", qPrintable(parser.errorText()));
        return BadInput;
    }
    if (parser.isSet(QStringLiteral("help"))) {
        std::fputs(qPrintable(parser.helpText()), stdout);
        return Success;
    }
    const QStringList files = parser.positionalArguments();
    if (files.size() != 1) {
        std::fputs("loco info: expected exactly one FILE; usage: loco info FILE [--json]\n", stderr);
        return BadInput;
    }
    const GridParseResult result = loadGridFile(files.front().toStdString());
    if (!result.ok()) {
        for (const Error &e : result.errors)
            std::fprintf(stderr, "%s\n", e.toString().c_str());
        return BadInput;
    }
    if (parser.isSet(QStringLiteral("json")))
        std::fputs(QJsonDocument(toJson(result.organism)).toJson(QJsonDocument::Indented).constData(), stdout);
    else
        printTable(result.organism);
    return Success;
}

} // namespace loco::cli
