// SPDX-License-Identifier: GPL-3.0-or-later
#include "gaitcommands.h"

#include <utility>

namespace loco {

AddGaitCommand::AddGaitCommand(StudioDocument *document, NamedGait gait, Describe describe)
    : DescribedCommand(std::move(describe)), m_document(document), m_gait(std::move(gait)),
      m_index(static_cast<int>(document->gaits().size())), m_currentBefore(document->currentGait())
{
}

void AddGaitCommand::redo()
{
    m_document->insertGait(m_index, m_gait);
    m_document->setCurrentGait(m_index);
}

void AddGaitCommand::undo()
{
    m_document->removeGait(m_index);
    m_document->setCurrentGait(m_currentBefore);
}

RemoveGaitCommand::RemoveGaitCommand(StudioDocument *document, int index, Describe describe)
    : DescribedCommand(std::move(describe)), m_document(document),
      m_gait(document->gaits().at(static_cast<std::size_t>(index))), m_index(index),
      m_currentBefore(document->currentGait())
{
}

void RemoveGaitCommand::redo()
{
    m_document->removeGait(m_index);
}

void RemoveGaitCommand::undo()
{
    m_document->insertGait(m_index, m_gait);
    m_document->setCurrentGait(m_currentBefore);
}

RenameGaitCommand::RenameGaitCommand(StudioDocument *document, int index, QString name, Describe describe)
    : DescribedCommand(std::move(describe)), m_document(document), m_index(index),
      m_before(document->gaits().at(static_cast<std::size_t>(index)).name), m_after(std::move(name))
{
}

void RenameGaitCommand::redo()
{
    m_document->renameGait(m_index, m_after);
}

void RenameGaitCommand::undo()
{
    m_document->renameGait(m_index, m_before);
}

AddRunCommand::AddRunCommand(StudioDocument *document, std::optional<NamedGait> gait, std::optional<RunRecord> run,
                             Describe describe)
    : DescribedCommand(std::move(describe)), m_document(document), m_gait(std::move(gait)), m_run(std::move(run)),
      m_gaitIndex(static_cast<int>(document->gaits().size())), m_runIndex(static_cast<int>(document->runs().size())),
      m_currentBefore(document->currentGait())
{
}

void AddRunCommand::redo()
{
    if (m_run)
        m_document->addRun(*m_run);
    if (m_gait) {
        m_document->insertGait(m_gaitIndex, *m_gait);
        m_document->setCurrentGait(m_gaitIndex);
    }
}

void AddRunCommand::undo()
{
    if (m_gait) {
        m_document->removeGait(m_gaitIndex);
        m_document->setCurrentGait(m_currentBefore);
    }
    if (m_run)
        m_document->removeRun(m_runIndex);
}

} // namespace loco
