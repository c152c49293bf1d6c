#include "gaittable.h"

#include "document/gaitcommands.h"
#include "gaittablemodel.h"
#include "document/studiodocument.h"

#include <QAction>
#include <QContextMenuEvent>
#include <QEvent>
#include <QMenu>
#include <QHeaderView>
#include <QItemSelectionModel>

namespace loco {

GaitTable::GaitTable(StudioDocument *document, QWidget *parent)
    : QTableView(parent), m_document(document), m_model(new GaitTableModel(document, this))
{
    setModel(m_model);
    setSelectionBehavior(QAbstractItemView::SelectRows);
    setSelectionMode(QAbstractItemView::SingleSelection);
    setEditTriggers(QAbstractItemView::EditKeyPressed | QAbstractItemView::DoubleClicked);
    verticalHeader()->hide();
    horizontalHeader()->setStretchLastSection(true);
    horizontalHeader()->setSectionResizeMode(GaitTableModel::NameColumn, QHeaderView::ResizeToContents);
    connect(selectionModel(), &QItemSelectionModel::currentRowChanged, this, [this](const QModelIndex &current) {
        if (current.isValid())
            m_document->setCurrentGait(m_model->gaitIndexOf(current.row()));
        updateActions();
    });
    m_rename = new QAction(this);
    m_rename->setShortcut(QKeySequence(Qt::Key_F2));
    m_rename->setShortcutContext(Qt::WidgetShortcut);
    connect(m_rename, &QAction::triggered, this, [this] {
        const QModelIndex current = currentIndex();
        if (current.isValid() && m_model->gaitIndexOf(current.row()) >= 0)
            edit(m_model->index(current.row(), GaitTableModel::NameColumn));
    });
    m_delete = new QAction(this);
    m_delete->setShortcut(QKeySequence::Delete);
    m_delete->setShortcutContext(Qt::WidgetShortcut);
    connect(m_delete, &QAction::triggered, this, &GaitTable::deleteSelectedGait);
    addAction(m_rename);
    addAction(m_delete);
    retranslate();
    connect(m_document, &StudioDocument::currentGaitChanged, this, &GaitTable::selectCurrentGait);
    // A reset drops the selection; show the document's choice again.
    connect(m_model, &QAbstractItemModel::modelReset, this, &GaitTable::selectCurrentGait);
    selectCurrentGait();
}

void GaitTable::deleteSelectedGait()
{
    const QModelIndex current = currentIndex();
    const int gait = current.isValid() ? m_model->gaitIndexOf(current.row()) : -1;
    if (gait < 0)
        return;
    const QString name = m_document->gaits()[static_cast<std::size_t>(gait)].name;
    m_document->undoStack()->push(new RemoveGaitCommand(m_document, gait, [name] {
        return GaitTable::tr("Delete gait “%1”").arg(name);
    }));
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
    menu.exec(event->globalPos());
}

void GaitTable::updateActions()
{
    const QModelIndex current = currentIndex();
    const bool gait = current.isValid() && m_model->gaitIndexOf(current.row()) >= 0;
    m_rename->setEnabled(gait);
    m_delete->setEnabled(gait);
}

void GaitTable::retranslate()
{
    m_rename->setText(tr("&Rename"));
    m_rename->setToolTip(tr("Rename the selected gait (F2)"));
    m_delete->setText(tr("&Delete"));
    m_delete->setToolTip(tr("Delete the selected gait; Undo brings it back (Delete)"));
}

void GaitTable::selectCurrentGait()
{
    const int row = m_model->rowOfGait(m_document->currentGait());
    if (row < 0 || row >= m_model->rowCount()) {
        clearSelection();
        updateActions();
        return;
    }
    if (selectionModel()->currentIndex().row() != row || !selectionModel()->isRowSelected(row))
        selectionModel()->setCurrentIndex(m_model->index(row, 0),
                                          QItemSelectionModel::ClearAndSelect | QItemSelectionModel::Rows);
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
