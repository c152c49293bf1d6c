// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "describedcommand.h"
#include "studiodocument.h"

#include <optional>

namespace loco {

// A continued run's result in place of what its stop added: the gait and
// the run record of the same name are replaced where they stand (the gait
// becomes current), so stopping and continuing a run leaves one gait, not
// one per stop. A part the user has renamed or deleted since is added
// again instead. Undo puts back what the stop had added.
class UpdateRunCommand final : public DescribedCommand
{
public:
    UpdateRunCommand(StudioDocument *document, std::optional<NamedGait> gait, std::optional<RunRecord> run,
                     Describe describe);
    Q_DISABLE_COPY_MOVE(UpdateRunCommand)

    void undo() override;
    void redo() override;
    // Where the gait lands, -1 without one.
    int gaitIndex() const { return m_gait ? m_gaitIndex : -1; }

private:
    StudioDocument *m_document; // owns the undo stack, so it outlives every command
    std::optional<NamedGait> m_gait;
    std::optional<NamedGait> m_gaitBefore; // none: the gait is added
    std::optional<RunRecord> m_run;
    std::optional<RunRecord> m_runBefore;  // none: the record is added
    int m_gaitIndex = -1;
    int m_runIndex = -1;
    int m_currentBefore = -1;
};

} // namespace loco
