// SPDX-License-Identifier: GPL-3.0-or-later
#include "updateruncommand.h"

#include <utility>

namespace loco {

namespace {

template <typename List>
int indexNamed(const List &list, const QString &name)
{
    for (std::size_t i = 0; i < list.size(); ++i)
        if (list[i].name == name)
            return static_cast<int>(i);
    return -1;
}

std::vector<RunRecord> withRun(std::vector<RunRecord> runs, int index, const std::optional<RunRecord> &run)
{
    if (run)
        runs[static_cast<std::size_t>(index)] = *run;
    else
        runs.erase(runs.begin() + index);
    return runs;
}

} // namespace

UpdateRunCommand::UpdateRunCommand(StudioDocument *document, std::optional<NamedGait> gait, std::optional<RunRecord> run,
                                   Describe describe)
    : DescribedCommand(std::move(describe)), m_document(document), m_gait(std::move(gait)), m_run(std::move(run)),
      m_currentBefore(document->currentGait())
{
    if (m_gait) {
        m_gaitIndex = indexNamed(document->gaits(), m_gait->name);
        if (m_gaitIndex >= 0)
            m_gaitBefore = document->gaits()[static_cast<std::size_t>(m_gaitIndex)];
        else
            m_gaitIndex = static_cast<int>(document->gaits().size());
    }
    if (m_run) {
        m_runIndex = indexNamed(document->runs(), m_run->name);
        if (m_runIndex >= 0)
            m_runBefore = document->runs()[static_cast<std::size_t>(m_runIndex)];
        else
            m_runIndex = static_cast<int>(document->runs().size());
    }
}

void UpdateRunCommand::redo()
{
    if (m_run) {
        if (m_runBefore)
            m_document->replaceRuns(withRun(m_document->runs(), m_runIndex, m_run));
        else
            m_document->addRun(*m_run);
    }
    if (m_gait) {
        if (m_gaitBefore)
            m_document->removeGait(m_gaitIndex);
        m_document->insertGait(m_gaitIndex, *m_gait);
        m_document->setCurrentGait(m_gaitIndex);
    }
}

void UpdateRunCommand::undo()
{
    if (m_gait) {
        m_document->removeGait(m_gaitIndex);
        if (m_gaitBefore)
            m_document->insertGait(m_gaitIndex, *m_gaitBefore);
        m_document->setCurrentGait(m_currentBefore);
    }
    if (m_run)
        m_document->replaceRuns(withRun(m_document->runs(), m_runIndex, m_runBefore));
}

} // namespace loco
