// SPDX-License-Identifier: GPL-3.0-or-later
#include "gridwriter.h"

#include "gridlimits.h"

namespace loco {

namespace {

// Header values are one line of printable text: line breaks and control
// characters become spaces, overlong values are cut at a character boundary.
std::string headerValue(const std::string &value)
{
    std::string clean;
    for (char c : value) {
        const auto u = static_cast<unsigned char>(c);
        clean += (u < 0x20 || u == 0x7F) ? ' ' : c;
    }
    const auto first = clean.find_first_not_of(' ');
    clean = first == std::string::npos ? std::string() : clean.substr(first);
    clean.erase(clean.find_last_not_of(' ') + 1);
    if (clean.size() > grid::kMaxHeaderValueChars) {
        std::size_t cut = grid::kMaxHeaderValueChars;
        while (cut > 0 && (static_cast<unsigned char>(clean[cut]) & 0xC0) == 0x80)
            --cut;
        clean.resize(cut);
    }
    return clean;
}

} // namespace

std::string writeGrid(const Organism &organism)
{
    std::string text = "# LocoStudio organism grid (docs/robot-format.md)\n";
    text += "format: 1\n";
    const std::string name = headerValue(organism.name());
    if (!name.empty())
        text += "name: " + name + "\n";
    const std::string description = headerValue(organism.description());
    if (!description.empty())
        text += "description: " + description + "\n";
    text += organism.canonicalGrid();
    return text;
}

} // namespace loco
