// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "describedcommand.h"
#include "studiodocument.h"

#include <optional>

namespace loco {

// Puts a gait library in the document (a finished build, or the entries a
// cancelled one got through) or removes it, as one undo step: a library
// costs minutes to hours of simulation, so losing one by mistake must be
// undoable like any other edit.
class SetLibraryCommand final : public DescribedCommand
{
public:
    SetLibraryCommand(StudioDocument *document, std::optional<GaitLibrary> after, Describe describe);
    Q_DISABLE_COPY_MOVE(SetLibraryCommand)

    void undo() override;
    void redo() override;

private:
    StudioDocument *m_document; // owns the undo stack, so it outlives every command
    std::optional<GaitLibrary> m_before;
    std::optional<GaitLibrary> m_after;
};

} // namespace loco
