// SPDX-License-Identifier: GPL-3.0-or-later
#include "organismcomment.h"

#include "exporttext.h"

#include <sstream>

namespace loco {

std::string organismComment(const Organism &organism, std::string_view format, const SimConfig &config)
{
    std::ostringstream out;
    out << "  LocoStudio organism \"" << commentSafe(organism.name()) << "\" as " << format << " (docs/export.md).\n"
        << "  Made by loco " << LOCO_VERSION << " from the organism with content hash\n  "
        << organism.contentHash() << ",\n"
        << "  " << organism.moduleCount() << " modules, grid (one row per line):\n";
    std::istringstream grid(organism.canonicalGrid());
    for (std::string line; std::getline(grid, line);)
        out << "    " << commentSafe(line) << "\n";
    out << "  Model (SimConfig): module edge " << roundTripNumber(config.moduleSize) << " m, module mass "
        << roundTripNumber(config.moduleMass) << " kg (two halves of " << roundTripNumber(config.moduleMass / 2)
        << " kg), hinge range +-pi/2,\n"
        << "  effort " << roundTripNumber(config.torqueLimit) << " N m, velocity "
        << roundTripNumber(config.maxJointSpeed) << " rad/s. Start pose: every hinge at 0, box bottoms on z = 0.\n";
    return out.str();
}

} // namespace loco
