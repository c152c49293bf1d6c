// SPDX-License-Identifier: GPL-3.0-or-later
#include "cpgkind.h"

namespace loco {

std::string_view cpgKindName(CpgKind kind)
{
    switch (kind) {
    case CpgKind::Sine:
        return "sine";
    case CpgKind::Nonlinear:
        return "nonlinear";
    case CpgKind::FbNonlinear:
        return "fb-nonlinear";
    case CpgKind::NonlinearTwoSided:
        return "nonlinear-2s";
    }
    return {}; // only for a value cast from outside the enum
}

std::optional<CpgKind> cpgKindFromName(std::string_view name)
{
    for (CpgKind kind : kCpgKinds) {
        if (name == cpgKindName(kind))
            return kind;
    }
    return std::nullopt;
}

std::string cpgKindChoices()
{
    std::string text;
    const std::size_t n = std::size(kCpgKinds);
    for (std::size_t i = 0; i < n; ++i) {
        if (i > 0)
            text += i + 1 == n ? " or " : ", ";
        text += cpgKindName(kCpgKinds[i]);
    }
    return text;
}

} // namespace loco
