// SPDX-License-Identifier: GPL-3.0-or-later
#include "setrobotresultcommand.h"

#include <utility>

namespace loco {

SetRobotResultCommand::SetRobotResultCommand(StudioDocument *document, const Gait &gait,
                                             std::optional<RobotResult> after, Describe describe)
    : DescribedCommand(std::move(describe)), m_document(document), m_key(gaitKey(gait)), m_after(after)
{
    if (const GaitResults *results = document->results(m_key))
        m_before = results->robot;
}

void SetRobotResultCommand::undo()
{
    m_document->setRobotResult(m_key, m_before);
}

void SetRobotResultCommand::redo()
{
    m_document->setRobotResult(m_key, m_after);
}

} // namespace loco
