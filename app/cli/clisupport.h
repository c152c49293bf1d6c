// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "result.h"
#include "organism/organism.h"
#include "sim/failurescenario.h"

#include <QCommandLineParser>
#include <QString>

#include <optional>

namespace loco::cli {

// Prints "FILE:LINE:COL: message" (or "FILE: message") to stderr.
void printError(const Error &error);
void printUsageError(const QString &verb, const QString &message);

// Loads a robot file, printing every problem; nullopt when invalid.
std::optional<Organism> loadOrganism(const QString &path);

// Parses a verb's arguments; returns an exit code to stop with, or nullopt
// to go on. Handles --help.
std::optional<int> parseVerbArguments(QCommandLineParser &parser, const QStringList &arguments,
                                      const QString &verb);

// A number option: nullopt when absent; prints a usage error and sets
// `bad` when present but not a finite number.
std::optional<double> numberOption(const QCommandLineParser &parser, const QString &name, const QString &verb,
                                   bool &bad);

// The --fail option: the scenario given, `fallback` when absent, healthy for
// "none"; nullopt (message printed as --fail:COL: ...) when malformed.
// Failures as the command line writes them: MODULE:STATE[=VALUE],... or
// "none" for a healthy robot.
Result<FailureScenario> parseFailuresArgument(const std::string &text, int moduleCount);
std::optional<FailureScenario> failOption(const QCommandLineParser &parser, int moduleCount,
                                          const FailureScenario &fallback);

// Writes a text file atomically; false when it cannot.
bool writeTextFile(const QString &path, const std::string &text);

} // namespace loco::cli
