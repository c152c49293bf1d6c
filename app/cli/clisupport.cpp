// SPDX-License-Identifier: GPL-3.0-or-later
#include "clisupport.h"

#include "exitcode.h"
#include "organism/gridfile.h"
#include "atomicfile.h"

#include <cmath>
#include <cstdio>

namespace loco::cli {

void printError(const Error &error)
{
    std::fprintf(stderr, "%s\n", error.toString().c_str());
}

void printUsageError(const QString &verb, const QString &message)
{
    std::fprintf(stderr, "loco %s: %s (see 'loco %s --help')\n", qPrintable(verb), qPrintable(message),
                 qPrintable(verb));
}

std::optional<Organism> loadOrganism(const QString &path)
{
    GridParseResult result = loadGridFile(path.toStdString());
    if (!result.ok()) {
        for (const Error &e : result.errors)
            printError(e);
        return std::nullopt;
    }
    return std::move(result.organism);
}

std::optional<int> parseVerbArguments(QCommandLineParser &parser, const QStringList &arguments, const QString &verb)
{
    parser.addHelpOption();
    if (!parser.parse(arguments)) {
        printUsageError(verb, parser.errorText());
        return BadInput;
    }
    if (parser.isSet(QStringLiteral("help"))) {
        std::fputs(qPrintable(parser.helpText()), stdout);
        return Success;
    }
    return std::nullopt;
}

std::optional<double> numberOption(const QCommandLineParser &parser, const QString &name, const QString &verb,
                                   bool &bad)
{
    if (!parser.isSet(name))
        return std::nullopt;
    bool ok = false;
    const double value = parser.value(name).toDouble(&ok);
    if (!ok || !std::isfinite(value)) {
        printUsageError(verb, QStringLiteral("--%1 expects a number, got '%2'").arg(name, parser.value(name)));
        bad = true;
        return std::nullopt;
    }
    return value;
}

Result<FailureScenario> parseFailuresArgument(const std::string &text, int moduleCount)
{
    if (text == "none")
        return FailureScenario();
    return FailureScenario::parse(text, moduleCount);
}

std::optional<FailureScenario> failOption(const QCommandLineParser &parser, int moduleCount,
                                          const FailureScenario &fallback)
{
    if (!parser.isSet(QStringLiteral("fail")))
        return fallback;
    auto parsed = parseFailuresArgument(parser.value(QStringLiteral("fail")).toStdString(), moduleCount);
    if (!parsed) {
        std::fprintf(stderr, "--fail:%d: %s\n", parsed.error().column, parsed.error().message.c_str());
        return std::nullopt;
    }
    return *parsed;
}

bool writeTextFile(const QString &path, const std::string &text)
{
    return writeFileAtomically(path, QByteArray::fromStdString(text)).ok();
}

} // namespace loco::cli
