// SPDX-License-Identifier: GPL-3.0-or-later
#include "validatecommand.h"

#include "exitcode.h"
#include "organism/gridfile.h"

#include <QCommandLineParser>
#include <QCoreApplication>

#include <cstdio>

namespace loco::cli {

int runValidate(const QStringList &arguments)
{
    QCommandLineParser parser;
    parser.setApplicationDescription(QStringLiteral("Check robot files (.grid) and report every problem."));
    parser.addHelpOption();
    parser.addOption({{QStringLiteral("q"), QStringLiteral("quiet")},
                      QStringLiteral("Print only problems, not the OK lines.")});
    parser.addPositionalArgument(QStringLiteral("files"), QStringLiteral("Robot files to check."),
                                 QStringLiteral("FILE..."));
    if (!parser.parse(arguments)) {
        std::fprintf(stderr, "loco validate: %s\n", qPrintable(parser.errorText()));
        return BadInput;
    }
    if (parser.isSet(QStringLiteral("help"))) {
        std::fputs(qPrintable(parser.helpText()), stdout);
        return Success;
    }
    const QStringList files = parser.positionalArguments();
    if (files.isEmpty()) {
        std::fputs("loco validate: no files given; usage: loco validate FILE...\n", stderr);
        return BadInput;
    }
    int invalid = 0;
    for (const QString &file : files) {
        const GridParseResult result = loadGridFile(file.toStdString());
        if (result.ok()) {
            if (!parser.isSet(QStringLiteral("quiet")))
                std::printf("%s: ok (%s, %d modules)\n", qPrintable(file), result.organism.name().c_str(),
                            result.organism.moduleCount());
            continue;
        }
        ++invalid;
        for (const Error &e : result.errors)
            std::fprintf(stderr, "%s\n", e.toString().c_str());
    }
    std::fflush(stdout);
    if (invalid > 0) {
        std::fprintf(stderr, "%d of %lld files invalid\n", invalid, static_cast<long long>(files.size()));
        return BadInput;
    }
    return Success;
}

} // namespace loco::cli
