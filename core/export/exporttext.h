// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <Eigen/Core>

#include <string>
#include <string_view>

namespace loco {

// The shortest decimal text that reads back to exactly `value` (what
// printf's %.17g guarantees, without its noise digits: 0.05, not
// 0.050000000000000003). Always has a '.' or an exponent, so C reads it as
// a double, never an int.
std::string roundTripNumber(double value);

// `text` made safe inside a C block comment or an XML comment: no comment
// terminators or openers, no "--" or "??", control characters replaced by
// spaces.
std::string commentSafe(std::string_view text);

// `text` with XML's five special characters as entities, for attributes.
std::string xmlEscape(std::string_view text);

// "x y z", each as roundTripNumber writes it and never "-0.0".
std::string vectorText(const Eigen::Vector3d &v);

} // namespace loco
