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

} // namespace loco
