// SPDX-License-Identifier: GPL-3.0-or-later
#include "shapedocument.h"

#include <QCoreApplication>
#include <QLocale>

namespace loco {

StudioDocument::Content shapeDocumentContent(const ShapeRun &run, const ShapeResult &shape,
                                             const OptimizerSettings &base)
{
    StudioDocument::Content content;
    content.cells = StudioDocument::cellsOf(shape.organism);
    content.name = QString::fromStdString(shape.organism.name());
    const QLocale locale;
    QString description = QCoreApplication::translate("ShapeDocument", "Suggested by a shape search (seed %1): Δx %2 m")
                              .arg(run.settings.seed)
                              .arg(locale.toString(shape.healthyDx, 'f', 3));
    if (shape.worstFailureDx)
        description += QCoreApplication::translate("ShapeDocument", ", %1 m with %2")
                           .arg(locale.toString(*shape.worstFailureDx, 'f', 3), QString::fromStdString(shape.worstFailure));
    content.description = description;
    content.gaits.push_back({QCoreApplication::translate("ShapeDocument", "%1 gait").arg(content.name), shape.gait});
    content.currentGait = 0;
    // The base's training scenarios name the old robot's modules.
    content.settings = base.forAnotherRobot();
    OptimizationRequest &request = content.settings.request;
    request.kind = run.settings.kind;
    request.task = run.settings.task;
    request.weights = run.settings.weights;
    request.sim = run.settings.sim;
    request.seconds = run.settings.seconds;
    return content;
}

} // namespace loco
