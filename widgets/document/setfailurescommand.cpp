// SPDX-License-Identifier: GPL-3.0-or-later
#include "setfailurescommand.h"

#include <QCoreApplication>

#include <utility>

namespace loco {

namespace {
constexpr int kCommandId = 0x0fa11ed; // any constant unique among the studio's commands
} // namespace

SetFailuresCommand::SetFailuresCommand(StudioDocument *document, FailureScenario after, Describe describe,
                                       int mergeModule)
    : DescribedCommand(std::move(describe)), m_document(document), m_before(document->failures()), m_after(std::move(after)),
      m_mergeModule(mergeModule)
{
}

void SetFailuresCommand::undo()
{
    m_document->setFailures(m_before);
}

void SetFailuresCommand::redo()
{
    m_document->setFailures(m_after);
}

int SetFailuresCommand::id() const
{
    return m_mergeModule > 0 ? kCommandId : -1;
}

bool SetFailuresCommand::mergeWith(const QUndoCommand *other)
{
    const auto *next = dynamic_cast<const SetFailuresCommand *>(other);
    if (!next || next->m_mergeModule != m_mergeModule || next->m_document != m_document)
        return false;
    m_after = next->m_after;
    setObsolete(m_after == m_before);
    return true;
}

void adoptRobotDiagnosis(StudioDocument &document, const FailureScenario &diagnosed)
{
    if (diagnosed == document.failures())
        return;
    const QString text = QString::fromStdString(diagnosed.toString());
    document.undoStack()->push(new SetFailuresCommand(&document, diagnosed, [text] {
        return text.isEmpty() ? QCoreApplication::translate("loco::SetFailuresCommand",
                                                            "Use the robot's diagnosis: every module healthy")
                              : QCoreApplication::translate("loco::SetFailuresCommand", "Use the robot's diagnosis: %1")
                                    .arg(text);
    }));
}

} // namespace loco
