// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <optional>
#include <string>
#include <string_view>

namespace loco {

// The three central pattern generators of the thesis (3.1.1, 3.1.2, 4.3.3),
// and a documented variant of the nonlinear one (docs/simulation.md,
// "Nonlinear CPG variants"): the same equations with a two-sided output,
// as in the salamander model the thesis took the CPG from.
enum class CpgKind { Sine, Nonlinear, FbNonlinear, NonlinearTwoSided };

inline constexpr CpgKind kCpgKinds[] = {CpgKind::Sine, CpgKind::Nonlinear, CpgKind::FbNonlinear,
                                        CpgKind::NonlinearTwoSided};

std::string_view cpgKindName(CpgKind kind); // "sine", "nonlinear", "fb-nonlinear", "nonlinear-2s"
std::optional<CpgKind> cpgKindFromName(std::string_view name);
// "sine, nonlinear, fb-nonlinear or nonlinear-2s", for messages.
std::string cpgKindChoices();

} // namespace loco
