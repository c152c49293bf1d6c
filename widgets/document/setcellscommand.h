#pragma once

#include "describedcommand.h"
#include "studiodocument.h"

#include <optional>

namespace loco {

// One edit of the organism's cells: stores the cells before and after, so
// undo and redo restore them exactly, and the failures before and after, which
// follow their modules when the edit renumbers them. Commands pushed with the
// same non-zero stroke number merge, which makes one mouse drag one undo step.
class SetCellsCommand final : public DescribedCommand
{
public:
    SetCellsCommand(StudioDocument *document, GridCells before, GridCells after, const QString &text,
                    int stroke = 0, const QString &strokeText = QString());
    // With the failures to set after the edit (the document's are restored
    // on undo).
    SetCellsCommand(StudioDocument *document, GridCells before, GridCells after, FailureScenario failuresAfter,
                    const QString &text, int stroke = 0, const QString &strokeText = QString());
    Q_DISABLE_COPY_MOVE(SetCellsCommand)

    void undo() override;
    void redo() override;
    int id() const override;
    bool mergeWith(const QUndoCommand *other) override;

    // Names the edit by translation sources (context "loco::OrganismEditor"),
    // so retranslate() can say it in the language switched to later.
    void setTextSources(const char *text, const char *strokeText);
    void retranslate() override;

    const GridCells &before() const { return m_before; }
    const GridCells &after() const { return m_after; }

private:
    StudioDocument *m_document; // owns the undo stack, so it outlives every command
    GridCells m_before;
    GridCells m_after;
    FailureScenario m_failuresBefore;
    std::optional<FailureScenario> m_failuresAfter;
    int m_stroke;
    QString m_strokeText;
    const char *m_textSource = nullptr;
    const char *m_strokeTextSource = nullptr;
    bool m_merged = false; // shows the stroke's text
};

} // namespace loco
