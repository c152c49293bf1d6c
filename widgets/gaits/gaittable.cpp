// SPDX-License-Identifier: GPL-3.0-or-later
#include "gaittable.h"

#include "atomicfile.h"
#include "document/gaitcommands.h"
#include "document/studiodocument.h"
#include "gaitmeasurer.h"
#include "gaitsortproxy.h"
#include "gaittablecsv.h"
#include "gaittablemodel.h"

#include <QAction>
#include <QContextMenuEvent>
#include <QEvent>
#include <QFileDialog>
#include <QHeaderView>
#include <QItemSelectionModel>
#include <QMenu>
#include <QMessageBox>

namespace loco {

GaitTable::GaitTable(StudioDocument *document, QWidget *parent)
    : QTableView(parent), m_document(document), m_measurer(new GaitMeasurer(document, this)),
      m_model(new GaitTableModel(document, m_measurer, this)), m_proxy(new GaitSortProxy(this))
{
    m_proxy->setSourceModel(m_model);
    setModel(m_proxy);
    setSelectionBehavior(QAbstractItemView::SelectRows);
    setSelectionMode(QAbstractItemView::SingleSelection);
    setEditTriggers(QAbstractItemView::EditKeyPressed | QAbstractItemView::DoubleClicked);
    verticalHeader()->hide();
    // Every column as wide as its header or cells. No stretched last
    // column: without room to stretch, Qt gives it the default width and
    // cuts its header ("Robot Δx (m)" at 1366×768).
    horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
    // Unsorted until a header is clicked; a third click unsorts again.
    horizontalHeader()->setSortIndicatorClearable(true);
    horizontalHeader()->setSortIndicator(-1, Qt::AscendingOrder);
    setSortingEnabled(true);
    connect(selectionModel(), &QItemSelectionModel::currentRowChanged, this, [this](const QModelIndex &current) {
        if (current.isValid())
            m_document->setCurrentGait(m_model->gaitIndexOf(m_proxy->mapToSource(current).row()));
        updateActions();
    });
    m_rename = new QAction(this);
    m_rename->setShortcut(QKeySequence(Qt::Key_F2));
    m_rename->setShortcutContext(Qt::WidgetShortcut);
    connect(m_rename, &QAction::triggered, this, [this] {
        const int row = currentSourceRow();
        if (row >= 0 && m_model->gaitIndexOf(row) >= 0)
            edit(m_proxy->mapFromSource(m_model->index(row, GaitTableModel::NameColumn)));
    });
    m_delete = new QAction(this);
    m_delete->setShortcut(QKeySequence::Delete);
    m_delete->setShortcutContext(Qt::WidgetShortcut);
    connect(m_delete, &QAction::triggered, this, &GaitTable::deleteSelectedGait);
    m_exportCsv = new QAction(this);
    connect(m_exportCsv, &QAction::triggered, this, &GaitTable::exportCsv);
    addAction(m_rename);
    addAction(m_delete);
    retranslate();
    connect(m_document, &StudioDocument::currentGaitChanged, this, &GaitTable::selectCurrentGait);
    // A reset drops the selection; show the document's choice again.
    connect(m_proxy, &QAbstractItemModel::modelReset, this, &GaitTable::selectCurrentGait);
    selectCurrentGait();
}

int GaitTable::currentSourceRow() const
{
    const QModelIndex current = currentIndex();
    return current.isValid() ? m_proxy->mapToSource(current).row() : -1;
}

void GaitTable::deleteSelectedGait()
{
    const int row = currentSourceRow();
    const int gait = row >= 0 ? m_model->gaitIndexOf(row) : -1;
    if (gait < 0)
        return;
    const QString name = m_document->gaits()[static_cast<std::size_t>(gait)].name;
    m_document->undoStack()->push(new RemoveGaitCommand(m_document, gait, [name] {
        return GaitTable::tr("Delete gait “%1”").arg(name);
    }));
}

std::vector<int> GaitTable::rowsInViewOrder() const
{
    std::vector<int> rows;
    for (int row = 0; row < m_proxy->rowCount(); ++row)
        rows.push_back(m_proxy->mapToSource(m_proxy->index(row, 0)).row());
    return rows;
}

QString GaitTable::exportCsvTo(const QString &path) const
{
    if (const auto written = writeFileAtomically(path, gaitTableCsv(*m_model, rowsInViewOrder()).toUtf8()); !written)
        return tr("Could not write %1: %2").arg(path, QString::fromStdString(written.error().message));
    return {};
}

void GaitTable::exportCsv()
{
    const QString path = QFileDialog::getSaveFileName(this, tr("Export gait table"), QString(), tr("CSV table (*.csv)"));
    if (path.isEmpty())
        return;
    const QString error = exportCsvTo(path);
    if (!error.isEmpty())
        QMessageBox::warning(this, tr("Export gait table"), error);
}

void GaitTable::contextMenuEvent(QContextMenuEvent *event)
{
    const QModelIndex at = indexAt(event->pos());
    if (at.isValid())
        setCurrentIndex(at);
    updateActions();
    QMenu menu(this);
    menu.addAction(m_rename);
    menu.addAction(m_delete);
    menu.addSeparator();
    menu.addAction(m_exportCsv);
    menu.exec(event->globalPos());
}

void GaitTable::updateActions()
{
    const int row = currentSourceRow();
    const bool gait = row >= 0 && m_model->gaitIndexOf(row) >= 0;
    m_rename->setEnabled(gait);
    m_delete->setEnabled(gait);
}

void GaitTable::retranslate()
{
    m_rename->setText(tr("&Rename"));
    m_rename->setToolTip(tr("Rename the selected gait (F2)"));
    m_delete->setText(tr("&Delete"));
    m_delete->setToolTip(tr("Delete the selected gait; Undo brings it back (Delete)"));
    m_exportCsv->setText(tr("Gait Table as &CSV…"));
    m_exportCsv->setToolTip(tr("Write the gait table, as sorted, to a CSV file"));
}

void GaitTable::selectCurrentGait()
{
    const int row = m_model->rowOfGait(m_document->currentGait());
    if (row < 0 || row >= m_model->rowCount()) {
        clearSelection();
        updateActions();
        return;
    }
    const QModelIndex shown = m_proxy->mapFromSource(m_model->index(row, 0));
    if (selectionModel()->currentIndex().row() != shown.row() || !selectionModel()->isRowSelected(shown.row()))
        selectionModel()->setCurrentIndex(shown, QItemSelectionModel::ClearAndSelect | QItemSelectionModel::Rows);
}

void GaitTable::changeEvent(QEvent *event)
{
    // The model's header and cells are translated when asked again.
    if (event->type() == QEvent::LanguageChange) {
        Q_EMIT m_model->headerDataChanged(Qt::Horizontal, 0, GaitTableModel::ColumnCount - 1);
        retranslate();
        viewport()->update();
    }
    QTableView::changeEvent(event);
}

} // namespace loco
