#pragma once

#include <QTableView>

class QAction;

namespace loco {

class GaitTableModel;
class StudioDocument;

// The document's gaits under the built-in travelling wave; selecting a row
// makes it the current gait (the wave's row: none chosen). Gaits for
// another shape can be selected too (they are marked; the 3D view refuses
// to play them). F2 or a double click renames a gait, Delete removes it,
// both also from the context menu and both undoable.
class GaitTable final : public QTableView
{
    Q_OBJECT
    Q_DISABLE_COPY_MOVE(GaitTable)

public:
    explicit GaitTable(StudioDocument *document, QWidget *parent = nullptr);

    GaitTableModel *gaitModel() const { return m_model; }
    QAction *renameAction() const { return m_rename; }
    QAction *deleteAction() const { return m_delete; }
    // Removes the selected gait as an undo step (nothing for the wave's row).
    void deleteSelectedGait();

protected:
    void changeEvent(QEvent *event) override;
    void contextMenuEvent(QContextMenuEvent *event) override;

private:
    void selectCurrentGait();
    void retranslate();
    void updateActions();

    StudioDocument *m_document;
    GaitTableModel *m_model;
    QAction *m_rename = nullptr;
    QAction *m_delete = nullptr;
};

} // namespace loco
