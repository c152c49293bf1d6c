// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "sim/simconfig.h"

#include <QJsonObject>
#include <QString>

#include <optional>

namespace loco {

class StudioDocument;

// Where the document's physics came from when a calibration on a robot set
// them (docs/calibration.md, "Studio"): the robot, the day, and the physics
// the fit gave. The physics are "calibrated" while the request's SimConfig
// still equals these; a later edit of any physics value ends that without
// erasing the record, and an undo back to them brings it back.
struct PhysicsCalibration
{
    QString robot;   // the robot's id
    QString date;    // ISO 8601, as the recording has it
    SimConfig physics;

    QJsonObject toJson() const;
    // A bad member is an error naming it ("calibration.robot must be a string").
    static std::optional<PhysicsCalibration> fromJson(const QJsonObject &object, QString *error = nullptr);
    bool operator==(const PhysicsCalibration &) const = default;
};

// Sets the document's physics to `calibration.physics`, the record beside
// them, as one undo step ("Apply the calibration of ROBOT").
void applyCalibration(StudioDocument &document, const PhysicsCalibration &calibration);

} // namespace loco
