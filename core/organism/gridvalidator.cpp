// SPDX-License-Identifier: GPL-3.0-or-later
#include "gridvalidator.h"

#include "gridlimits.h"

#include <algorithm>

namespace loco {

std::vector<std::vector<int>> connectedParts(const Organism &organism)
{
    std::vector<std::vector<int>> parts;
    std::vector<bool> seen(static_cast<std::size_t>(organism.moduleCount() + 1), false);
    for (const Module &start : organism.modules()) {
        if (seen[static_cast<std::size_t>(start.id)])
            continue;
        std::vector<int> part;
        std::vector<int> stack{start.id};
        seen[static_cast<std::size_t>(start.id)] = true;
        while (!stack.empty()) {
            const int id = stack.back();
            stack.pop_back();
            part.push_back(id);
            for (const Neighbor &n : organism.neighbors(id)) {
                if (!seen[static_cast<std::size_t>(n.moduleId)]) {
                    seen[static_cast<std::size_t>(n.moduleId)] = true;
                    stack.push_back(n.moduleId);
                }
            }
        }
        std::sort(part.begin(), part.end());
        parts.push_back(std::move(part));
    }
    return parts;
}

namespace {

std::string listIds(const std::vector<int> &ids)
{
    std::string text = ids.size() == 1 ? "module " : "modules ";
    for (std::size_t i = 0; i < ids.size(); ++i) {
        if (i > 0)
            text += ", ";
        text += std::to_string(ids[i]);
    }
    return text;
}

Error at(const std::string &file, const Module &m, std::string message)
{
    return {file, m.sourceLine, m.sourceColumn, std::move(message)};
}

} // namespace

Errors validateOrganism(const Organism &organism, const std::string &fileName)
{
    Errors errors;
    if (organism.isEmpty()) {
        errors.push_back({fileName, 1, 1, "empty organism: the grid has no modules"});
        return errors;
    }
    if (organism.moduleCount() > grid::kMaxModules) {
        errors.push_back(at(fileName, organism.module(grid::kMaxModules + 1),
                            "too many modules: " + std::to_string(organism.moduleCount())
                                + ", the limit is " + std::to_string(grid::kMaxModules)));
    }
    if (organism.rows() > grid::kMaxRows || organism.columns() > grid::kMaxColumns) {
        errors.push_back({fileName, 1, 1, "the organism spans " + std::to_string(organism.rows()) + "x"
                                              + std::to_string(organism.columns())
                                              + " cells; the limit is " + std::to_string(grid::kMaxRows)
                                              + "x" + std::to_string(grid::kMaxColumns)});
    }
    const auto parts = connectedParts(organism);
    if (parts.size() > 1) {
        std::string message = "the organism is in " + std::to_string(parts.size())
                              + " disconnected parts: ";
        for (std::size_t i = 0; i < parts.size(); ++i) {
            if (i > 0)
                message += "; ";
            message += listIds(parts[i]);
        }
        message += " (modules dock only to the four side neighbours)";
        errors.push_back(at(fileName, organism.module(parts[1].front()), message));
    }
    return errors;
}

} // namespace loco
