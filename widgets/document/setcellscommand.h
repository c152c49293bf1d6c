// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "describedcommand.h"
#include "studiodocument.h"

namespace loco {

// One edit of the organism's cells. Modules are numbered in reading order,
// so an edit can renumber modules it did not touch; whatever names modules
// by number (the failures, the optimizer's training scenarios) follows its
// module to the new number, and a removed module's entries go. Undo and
// redo restore cells, failures and scenarios exactly. Commands pushed with
// the same non-zero stroke number merge, which makes one mouse drag one
// undo step.
class SetCellsCommand final : public DescribedCommand
{
public:
    // `after` in the document's frame after the edit: a cell c of `before`
    // that stays is c + shift in `after` (see moveToOrigin in the editor).
    SetCellsCommand(StudioDocument *document, GridCells before, GridCells after, const QString &text,
                    int stroke = 0, const QString &strokeText = QString(), GridCell shift = {});
    Q_DISABLE_COPY_MOVE(SetCellsCommand)

    void undo() override;
    void redo() override;
    int id() const override;
    bool mergeWith(const QUndoCommand *other) override;

    // Names the edit by translation sources (context "loco::OrganismEditor"),
    // so retranslate() can say it in the language switched to later.
    void setTextSources(const char *text, const char *strokeText);
    void retranslate() override;

    const GridCells &before() const { return m_before.cells; }
    const GridCells &after() const { return m_after.cells; }

private:
    StudioDocument *m_document; // owns the undo stack, so it outlives every command
    StudioDocument::CellEdit m_before; // shift: from `after` back to `before`
    StudioDocument::CellEdit m_after;
    int m_stroke;
    QString m_strokeText;
    const char *m_textSource = nullptr;
    const char *m_strokeTextSource = nullptr;
    bool m_merged = false; // shows the stroke's text
};

} // namespace loco
