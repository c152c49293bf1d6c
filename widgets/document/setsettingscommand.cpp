// SPDX-License-Identifier: GPL-3.0-or-later
#include "setsettingscommand.h"

#include "studiodocument.h"

#include <utility>

namespace loco {

namespace {
constexpr int kCommandId = 0x5e77195; // any constant unique among the studio's commands
} // namespace

SetSettingsCommand::SetSettingsCommand(StudioDocument *document, OptimizerSettings after, QString field,
                                       Describe describe)
    : DescribedCommand(std::move(describe)), m_document(document), m_before(document->settings()),
      m_after(std::move(after)), m_field(std::move(field))
{
}

void SetSettingsCommand::undo()
{
    m_document->setSettings(m_before);
}

void SetSettingsCommand::redo()
{
    m_document->setSettings(m_after);
}

int SetSettingsCommand::id() const
{
    return m_field.isEmpty() ? -1 : kCommandId;
}

bool SetSettingsCommand::mergeWith(const QUndoCommand *other)
{
    const auto *next = dynamic_cast<const SetSettingsCommand *>(other);
    if (!next || next->m_field != m_field || next->m_document != m_document)
        return false;
    m_after = next->m_after;
    setObsolete(m_after == m_before);
    return true;
}

} // namespace loco
