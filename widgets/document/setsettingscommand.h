// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "describedcommand.h"
#include "optimizersettings.h"

#include <QString>

namespace loco {

class StudioDocument;

// One edit of the optimizer and physics settings (a field of the Optimizer
// dock, the Failures dock's training scenarios, a checkpoint continued),
// undone and redone exactly. Edits of the same field in a row merge into
// one step, so spinning a spin box's arrows or typing a number is one
// undo; an edit that ends where it began leaves no step.
class SetSettingsCommand final : public DescribedCommand
{
public:
    // `field` names what was edited ("sim.friction", "seed", ...); an empty
    // field never merges.
    SetSettingsCommand(StudioDocument *document, OptimizerSettings after, QString field, Describe describe);
    Q_DISABLE_COPY_MOVE(SetSettingsCommand)

    void undo() override;
    void redo() override;
    int id() const override;
    bool mergeWith(const QUndoCommand *other) override;

    const QString &field() const { return m_field; }

private:
    StudioDocument *m_document; // owns the undo stack, so it outlives every command
    OptimizerSettings m_before;
    OptimizerSettings m_after;
    QString m_field;
};

} // namespace loco
