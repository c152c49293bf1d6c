// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "describedcommand.h"
#include "studiodocument.h"

#include <optional>

namespace loco {

// Records what the real robot did with a gait (its measured Δx), or clears
// it, as one undo step: a measurement is the user's data, not a cache.
class SetRobotResultCommand final : public DescribedCommand
{
public:
    SetRobotResultCommand(StudioDocument *document, const Gait &gait, std::optional<RobotResult> after,
                          Describe describe);
    Q_DISABLE_COPY_MOVE(SetRobotResultCommand)

    void undo() override;
    void redo() override;

private:
    StudioDocument *m_document; // owns the undo stack, so it outlives every command
    QByteArray m_key;
    std::optional<RobotResult> m_before;
    std::optional<RobotResult> m_after;
};

} // namespace loco
