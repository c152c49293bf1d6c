// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "describedcommand.h"
#include "shaperun.h"
#include "studiodocument.h"

#include <optional>

namespace loco {

// Puts a shape search's run in the document (a finished or cancelled
// search) or removes it, as one undo step: a run costs minutes of
// simulation, so losing one by mistake must be undoable like any edit.
class SetShapeRunCommand final : public DescribedCommand
{
public:
    SetShapeRunCommand(StudioDocument *document, std::optional<ShapeRun> after, Describe describe);
    Q_DISABLE_COPY_MOVE(SetShapeRunCommand)

    void undo() override;
    void redo() override;

private:
    StudioDocument *m_document; // owns the undo stack, so it outlives every command
    std::optional<ShapeRun> m_before;
    std::optional<ShapeRun> m_after;
};

} // namespace loco
