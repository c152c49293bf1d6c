// SPDX-License-Identifier: GPL-3.0-or-later
#include "setcellscommand.h"

#include "modulenumbering.h"

#include <QCoreApplication>

namespace loco {

namespace {
constexpr int kCommandId = 0x10c0ed17; // any constant unique among the studio's commands
} // namespace

SetCellsCommand::SetCellsCommand(StudioDocument *document, GridCells before, GridCells after, const QString &text,
                                 int stroke, const QString &strokeText, GridCell shift)
    : m_document(document), m_stroke(stroke), m_strokeText(strokeText.isEmpty() ? text : strokeText)
{
    const auto &scenarios = document->settings().request.scenarios;
    const std::map<int, int> renumbering = moduleRenumbering(before, after, shift);
    m_before = {std::move(before), GridCell{-shift.row, -shift.col}, document->failures(), scenarios};
    m_after = {std::move(after), shift, renumberFailures(document->failures(), renumbering), std::nullopt};
    if (scenarios)
        m_after.trainingScenarios = renumberScenarios(*scenarios, renumbering);
    setText(text);
}

// Name and description are left as they are: another command may have
// changed them since, and undoing a cell edit must not revert that.
void SetCellsCommand::undo()
{
    m_document->applyCellEdit(m_before);
}

void SetCellsCommand::redo()
{
    m_document->applyCellEdit(m_after);
}

void SetCellsCommand::setTextSources(const char *text, const char *strokeText)
{
    m_textSource = text;
    m_strokeTextSource = strokeText ? strokeText : text;
    retranslate();
}

void SetCellsCommand::retranslate()
{
    if (!m_textSource)
        return;
    m_strokeText = QCoreApplication::translate("loco::OrganismEditor", m_strokeTextSource);
    setText(m_merged ? m_strokeText : QCoreApplication::translate("loco::OrganismEditor", m_textSource));
}

int SetCellsCommand::id() const
{
    return m_stroke != 0 ? kCommandId : -1;
}

bool SetCellsCommand::mergeWith(const QUndoCommand *other)
{
    const auto *next = dynamic_cast<const SetCellsCommand *>(other);
    if (!next || next->m_stroke != m_stroke || next->m_document != m_document || next->m_before.cells != m_after.cells)
        return false;
    // The next edit started where this one ended: its result, with the
    // shifts of both (the failures it renumbered are already this one's).
    const GridCell shift{m_after.shift.row + next->m_after.shift.row, m_after.shift.col + next->m_after.shift.col};
    m_after = next->m_after;
    m_after.shift = shift;
    m_before.shift = {-shift.row, -shift.col};
    m_merged = true;
    setText(m_strokeText);
    // A stroke that ends where it began (drawn, then erased) leaves no step.
    setObsolete(m_after.cells == m_before.cells && m_after.failures == m_before.failures
                && m_after.trainingScenarios == m_before.trainingScenarios);
    return true;
}

} // namespace loco
