// SPDX-License-Identifier: GPL-3.0-or-later
#include "gaitcommand.h"

#include "clisupport.h"
#include "exitcode.h"
#include "fitness/evaluation.h"
#include "gait/gait.h"
#include "cpg/cpg.h"
#include "cpg/travellingwave.h"

#include <cmath>
#include <cstdio>

namespace loco::cli {

int runGait(const QStringList &arguments)
{
    const QString verb = QStringLiteral("gait");
    QCommandLineParser parser;
    parser.setApplicationDescription(QStringLiteral(
        "Write a hand-set gait. 'wave': the thesis's travelling wave (2.2.1), a sine CPG with equal\n"
        "amplitude and frequency and phase pi/c * i for module i. With the modules' heads pointing +x,\n"
        "a negative c moves the robot forward (+x), a positive c backward. With --cpg nonlinear (or\n"
        "another nonlinear kind) the same wave drives uncoupled nonlinear oscillators: R = amplitude,\n"
        "theta0 = pi/c * i, every w and phi zero."));
    parser.addPositionalArgument(QStringLiteral("kind"), QStringLiteral("Gait to write: wave."), QStringLiteral("wave"));
    parser.addPositionalArgument(QStringLiteral("robot"), QStringLiteral("Robot file (.grid)."), QStringLiteral("ROBOT"));
    parser.addOption({QStringLiteral("c"), QStringLiteral("Wave shape constant c (default -3)."), QStringLiteral("C"), QStringLiteral("-3")});
    parser.addOption({QStringLiteral("cpg"), QStringLiteral("CPG kind: %1 (default sine).").arg(QString::fromStdString(cpgKindChoices())),
                      QStringLiteral("KIND"), QStringLiteral("sine")});
    parser.addOption({QStringLiteral("amplitude"), QStringLiteral("Amplitude A in rad (default pi/5, the upper bound)."),
                      QStringLiteral("A")});
    parser.addOption({QStringLiteral("frequency"), QStringLiteral("Frequency f in Hz (default the CPG's upper bound: 0.2 sine, 0.15 nonlinear)."),
                      QStringLiteral("F")});
    parser.addOption({{QStringLiteral("o"), QStringLiteral("out")}, QStringLiteral("Write to FILE instead of stdout."),
                      QStringLiteral("FILE")});
    parser.addOption({QStringLiteral("no-score"), QStringLiteral("Do not simulate the gait to record its fitness.")});
    if (auto stop = parseVerbArguments(parser, arguments, verb))
        return *stop;
    const QStringList positional = parser.positionalArguments();
    if (positional.size() != 2 || positional.at(0) != QLatin1String("wave")) {
        printUsageError(verb, QStringLiteral("usage: loco gait wave ROBOT [--c C] [--amplitude A] [--frequency F]"));
        return BadInput;
    }
    const auto kind = cpgKindFromName(parser.value(QStringLiteral("cpg")).toStdString());
    if (!kind) {
        printUsageError(verb, QStringLiteral("--cpg must be %1").arg(QString::fromStdString(cpgKindChoices())));
        return BadInput;
    }
    bool bad = false;
    const double c = numberOption(parser, QStringLiteral("c"), verb, bad).value_or(kForwardWave.c);
    const double amplitude = numberOption(parser, QStringLiteral("amplitude"), verb, bad).value_or(kForwardWave.amplitude);
    const double frequency = numberOption(parser, QStringLiteral("frequency"), verb, bad)
                                 .value_or(cpgParameterSpecs(*kind, 1).front().upper); // the kind's upper bound
    if (bad)
        return BadInput;
    if (c == 0 || amplitude < 0 || amplitude > M_PI / 2 || frequency < 0 || frequency > 5) {
        printUsageError(verb, QStringLiteral("need c != 0, 0 <= amplitude <= pi/2 and 0 <= frequency <= 5"));
        return BadInput;
    }
    const auto organism = loadOrganism(positional.at(1));
    if (!organism)
        return BadInput;

    Gait gait = gaitFor(*organism, *kind, travellingWave(*kind, organism->moduleCount(), c, amplitude, frequency));
    gait.provenance.method = waveProvenance(c, amplitude, frequency);
    if (!parser.isSet(QStringLiteral("no-score"))) {
        const Simulator simulator(*organism, gait.config, gait.failures);
        gait.fitness = evaluate(simulator, gait.kind, gait.parameters,
                                {gait.task, gait.weights, gait.duration}).fitness;
    }
    if (parser.isSet(QStringLiteral("out"))) {
        if (auto saved = saveGaitFile(gait, parser.value(QStringLiteral("out")).toStdString()); !saved) {
            printError(saved.error());
            return RuntimeFailure;
        }
        return Success;
    }
    std::fputs(gaitToJson(gait).c_str(), stdout);
    return Success;
}

} // namespace loco::cli
