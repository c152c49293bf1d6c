// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <QTableView>

#include <vector>

class QAction;

namespace loco {

class GaitMeasurer;
class GaitSortProxy;
class GaitTableModel;
class StudioDocument;

// The document's gaits under the built-in travelling wave, with the numbers
// that compare them (GaitTableModel), simulated in the background
// (GaitMeasurer). A click on a header sorts by that column, numbers as
// numbers; a third click goes back to the document's order. Selecting a
// row makes it the current gait (the wave's row: none chosen). Gaits for
// another shape can be selected too (they are marked; the 3D view refuses
// to play them). F2 or a double click renames a gait, Delete removes it,
// both also from the context menu and both undoable; the context menu and
// File ▸ Export also export the table as CSV.
class GaitTable final : public QTableView
{
    Q_OBJECT
    Q_DISABLE_COPY_MOVE(GaitTable)

public:
    explicit GaitTable(StudioDocument *document, QWidget *parent = nullptr);

    GaitTableModel *gaitModel() const { return m_model; }
    GaitSortProxy *sortProxy() const { return m_proxy; }
    GaitMeasurer *measurer() const { return m_measurer; }
    QAction *renameAction() const { return m_rename; }
    QAction *deleteAction() const { return m_delete; }
    QAction *exportCsvAction() const { return m_exportCsv; }
    // Removes the selected gait as an undo step (nothing for the wave's row).
    void deleteSelectedGait();
    // The model's rows in the order the view shows them.
    std::vector<int> rowsInViewOrder() const;
    // Writes the table as CSV (gaitTableCsv) in the view's order; the
    // message of what went wrong, or empty.
    QString exportCsvTo(const QString &path) const;

public Q_SLOTS:
    void exportCsv(); // asks for the file

protected:
    void changeEvent(QEvent *event) override;
    void contextMenuEvent(QContextMenuEvent *event) override;

private:
    int currentSourceRow() const;
    void selectCurrentGait();
    void retranslate();
    void updateActions();

    StudioDocument *m_document;
    GaitMeasurer *m_measurer;
    GaitTableModel *m_model;
    GaitSortProxy *m_proxy;
    QAction *m_rename = nullptr;
    QAction *m_delete = nullptr;
    QAction *m_exportCsv = nullptr;
};

} // namespace loco
