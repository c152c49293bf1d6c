// SPDX-License-Identifier: GPL-3.0-or-later
#include "shapegallery.h"

#include "editor/modulepainter.h"

#include <QEvent>
#include <QLocale>

#include <cmath>

namespace loco {

namespace {

// Metres to the millimetre, without the "-0.000" of a shape that stayed put.
QString metres(const QLocale &locale, double m)
{
    return locale.toString(std::abs(m) < 0.0005 ? 0.0 : m, 'f', 3);
}

} // namespace

ShapeGallery::ShapeGallery(QWidget *parent) : QListWidget(parent)
{
    setViewMode(QListView::IconMode);
    setIconSize(QSize(kThumbnailSize, kThumbnailSize));
    // A fixed cell: thumbnails line up and do not jump as texts change.
    setGridSize(QSize(kThumbnailSize + 56, kThumbnailSize + 58));
    setResizeMode(QListView::Adjust);
    setMovement(QListView::Static);
    setWordWrap(true);
    setSelectionMode(QAbstractItemView::SingleSelection);
    setAccessibleName(tr("Suggested shapes"));
    connect(this, &QListWidget::itemActivated, this, [this](QListWidgetItem *item) {
        if (item)
            Q_EMIT shapeActivated(item->data(KeyRole).toString());
    });
}

void ShapeGallery::showRun(const ShapeRun &run)
{
    m_shown = run;
    const QListWidgetItem *current = currentItem();
    const QString selected = current ? current->data(KeyRole).toString() : QString();
    // Updates do not scroll or flicker the list while it is rebuilt.
    setUpdatesEnabled(false);
    clear();
    const QLocale locale;
    int rank = 0;
    for (const ShapeResult *shape : m_shown.ranking()) {
        ++rank;
        const QString name = QString::fromStdString(shape->organism.name());
        QString text = tr("%1. %2").arg(rank).arg(name) + QLatin1Char('\n')
                       + tr("Δx %1 m").arg(metres(locale, shape->healthyDx));
        if (shape->worstFailureDx)
            text += QLatin1Char('\n') + tr("worst %1 m").arg(metres(locale, *shape->worstFailureDx));
        QString tip = tr("%1: score %2, from %3")
                          .arg(name, locale.toString(shape->score, 'f', 3), QString::fromStdString(shape->origin))
                      + QLatin1Char('\n')
                      + tr("%n module(s); budget %1, %2 true evaluations", nullptr, shape->organism.moduleCount())
                            .arg(locale.toString(shape->budget), locale.toString(shape->evaluations));
        if (shape->worstFailureDx)
            tip += QLatin1Char('\n') + tr("Worst single failure: %1").arg(QString::fromStdString(shape->worstFailure));
        if (shape->dropped)
            tip += QLatin1Char('\n') + tr("Dropped: it did not move at its first budget.");
        tip += QLatin1Char('\n') + tr("Double-click to open it with its gait in a new window.");
        auto *item = new QListWidgetItem(QIcon(cellsThumbnail(StudioDocument::cellsOf(shape->organism), kThumbnailSize)),
                                         text, this);
        item->setData(KeyRole, QString::fromStdString(shape->key));
        item->setToolTip(tip);
        item->setTextAlignment(Qt::AlignHCenter | Qt::AlignTop);
        item->setData(Qt::AccessibleTextRole, name);
        if (shape->dropped)
            item->setForeground(palette().color(QPalette::Disabled, QPalette::Text));
        if (!selected.isEmpty() && item->data(KeyRole).toString() == selected)
            setCurrentItem(item);
    }
    setUpdatesEnabled(true);
}

void ShapeGallery::clearRun()
{
    m_shown = {};
    clear();
}

void ShapeGallery::changeEvent(QEvent *event)
{
    if (event->type() == QEvent::LanguageChange) {
        setAccessibleName(tr("Suggested shapes"));
        showRun(m_shown);
    }
    QListWidget::changeEvent(event);
}

} // namespace loco
