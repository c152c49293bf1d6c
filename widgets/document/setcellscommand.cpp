#include "setcellscommand.h"

#include <QCoreApplication>

namespace loco {

namespace {
constexpr int kCommandId = 0x10c0ed17; // any constant unique among the studio's commands
} // namespace

SetCellsCommand::SetCellsCommand(StudioDocument *document, GridCells before, GridCells after, const QString &text,
                                 int stroke, const QString &strokeText)
    : m_document(document), m_before(std::move(before)), m_after(std::move(after)),
      m_failuresBefore(document->failures()), m_stroke(stroke), m_strokeText(strokeText.isEmpty() ? text : strokeText)
{
    setText(text);
}

SetCellsCommand::SetCellsCommand(StudioDocument *document, GridCells before, GridCells after,
                                 FailureScenario failuresAfter, const QString &text, int stroke,
                                 const QString &strokeText)
    : SetCellsCommand(document, std::move(before), std::move(after), text, stroke, strokeText)
{
    m_failuresAfter = std::move(failuresAfter);
}

// Name and description are left as they are now: another command may have
// changed them since, and undoing a cell edit must not revert that.
void SetCellsCommand::undo()
{
    m_document->setGrid(m_before, m_document->name(), m_document->description());
    if (m_failuresAfter)
        m_document->setFailures(m_failuresBefore);
}

void SetCellsCommand::redo()
{
    m_document->setGrid(m_after, m_document->name(), m_document->description());
    if (m_failuresAfter)
        m_document->setFailures(*m_failuresAfter);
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
    if (!next || next->m_stroke != m_stroke || next->m_document != m_document || next->m_before != m_after)
        return false;
    m_after = next->m_after;
    m_merged = true;
    if (next->m_failuresAfter)
        m_failuresAfter = next->m_failuresAfter;
    setText(m_strokeText);
    // A stroke that ends where it began (drawn, then erased) leaves no step.
    setObsolete(m_after == m_before);
    return true;
}

} // namespace loco
