// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "result.h"
#include "shapes/shapesearch.h"

#include <QJsonObject>
#include <QString>

#include <optional>
#include <vector>

namespace loco {

// A shape search of the project (Organism dock ▸ Suggest shapes…): the
// settings it ran with and every shape it scored with its gait, scores and
// budgets, as the search last reported them, plus the search's own state so
// a cancelled run can go on where it stopped. Document state like the gait
// library: set through SetShapeRunCommand, saved as "shape_search".
struct ShapeRun
{
    ShapeSearchSettings settings;
    std::vector<ShapeResult> shapes; // in the order they were first scored
    QJsonObject state;               // ShapeSearch::state(); empty when not kept
    bool complete = false;           // the budget was spent (not cancelled)

    // Best first, as ShapeSearch::ranking() orders them: score, then fewer
    // modules, then the order they were scored in.
    std::vector<const ShapeResult *> ranking() const;
    const ShapeResult *find(const std::string &key) const;
    // Puts a shape in (a new one) or in place of the one of its key (promoted).
    void update(ShapeResult shape);
};

// The project file's form ("shape_search", docs/shapes-studio.md). Shapes
// keep their .grid text and gait JSON, not the search's checkpoints (those
// are in "state").
QJsonObject shapeRunToJson(const ShapeRun &run);
// Missing optional keys keep their defaults; a bad value is an error naming
// its member ("shapes[2].grid: ...").
std::optional<ShapeRun> shapeRunFromJson(const QJsonObject &object, QString *error = nullptr);

} // namespace loco
