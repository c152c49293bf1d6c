// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "describedcommand.h"
#include "studiodocument.h"

namespace loco {

// One edit of the document's failures (marking a module, resetting them,
// playing a scenario of the failure map), undone and redone exactly. Edits
// of one module's value in a row (a spin box being turned) merge into one
// step.
class SetFailuresCommand final : public DescribedCommand
{
public:
    // mergeModule > 0: a value edit of that module, merged with the next one.
    SetFailuresCommand(StudioDocument *document, FailureScenario after, Describe describe, int mergeModule = 0);
    Q_DISABLE_COPY_MOVE(SetFailuresCommand)

    void undo() override;
    void redo() override;
    int id() const override;
    bool mergeWith(const QUndoCommand *other) override;

private:
    StudioDocument *m_document; // owns the undo stack, so it outlives every command
    FailureScenario m_before;
    FailureScenario m_after;
    int m_mergeModule;
};

// Makes what the robot diagnosed (its own failure diagnosis, telemetry
// 0x42) the document's failure scenario, as one undo step named after the
// robot ("Use the robot's diagnosis: 3:stuck=0.02"), so the view, the map
// and training play what the robot has. Nothing happens when the document
// already plays exactly that.
void adoptRobotDiagnosis(StudioDocument &document, const FailureScenario &diagnosed);

} // namespace loco
