// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

// Shared helpers of the analyses: CSV fields, ordering runs the way the spec
// lists its coordinates, and file-name slugs.

#include "experiment/analysisstudy.h"

#include <string>
#include <utility>
#include <vector>

namespace loco::analysis {

// A CSV field, quoted when it holds a comma, quote or newline.
std::string csvField(const std::string &text);
// A number to 12 significant digits; empty for NaN (a missing value).
std::string csvNumber(double value);

// A sort key that follows the spec's order (unknown values last, by name).
using OrderKey = std::vector<std::pair<int, std::string>>;
std::pair<int, std::string> robotOrder(const AnalysisStudy &study, const AnalysisRun &run);
std::pair<int, std::string> listOrder(const std::vector<std::string> &list, const std::string &value);
std::pair<int, std::string> settingOrder(const AnalysisStudy &study, const std::string &name, const SweptValue &value);

// "a=1 b=x" for the given settings of a run; "" for none.
std::string settingsText(const AnalysisRun &run, const std::vector<std::string> &names);

// The swept settings that take more than one value, in spec order.
std::vector<std::string> variedSettings(const AnalysisStudy &study);

// A readable, filesystem-safe name: [A-Za-z0-9._=-], the rest becomes '-'.
std::string slug(const std::string &text);

} // namespace loco::analysis
