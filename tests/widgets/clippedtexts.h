// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// What a user cannot read or reach in a window: texts cut or elided by a
// widget too small for them, widgets cut off by their parents (a direction
// a scroll area scrolls does not count: the user scrolls there), plot
// legends and axes outside what the plot shows. Each problem is one line
// naming the widget, its dock and its text.
#include "plot/qcustomplotheader.h"

#include <QAbstractButton>
#include <QAbstractScrollArea>
#include <QAbstractSpinBox>
#include <QComboBox>
#include <QDockWidget>
#include <QGroupBox>
#include <QHeaderView>
#include <QLabel>
#include <QStringList>
#include <QStyle>
#include <QStyleOptionComboBox>
#include <QTabBar>
#include <QToolButton>

#include <algorithm>

namespace loco::testsupport {

inline QString describeWidget(const QWidget *w, const QString &text = QString())
{
    QString where;
    for (const QWidget *p = w; p; p = p->parentWidget())
        if (const auto *dock = qobject_cast<const QDockWidget *>(p)) {
            where = QStringLiteral(" in %1").arg(dock->objectName());
            break;
        }
    QString name = QString::fromLatin1(w->metaObject()->className());
    if (!w->objectName().isEmpty())
        name += QLatin1Char('#') + w->objectName();
    if (!text.isEmpty())
        name += QStringLiteral(" “%1”").arg(text.simplified().left(60));
    return name + where;
}

// Whether all of `part` (in w's coordinates) can be seen inside every
// ancestor up to the window, scrolling where a scroll area scrolls.
inline bool reachable(const QWidget *w, const QRect &part)
{
    QRect r(w->mapToGlobal(part.topLeft()), part.size());
    int neededWidth = r.width(), neededHeight = r.height();
    for (const QWidget *p = w->parentWidget(); p; p = p->parentWidget()) {
        const QRect clip(p->mapToGlobal(QPoint(0, 0)), p->size());
        if (const auto *area = qobject_cast<const QAbstractScrollArea *>(p->parentWidget());
            area && area->viewport() == p) {
            // Scrolled into view, the part covers the viewport or fits it.
            if (area->verticalScrollBarPolicy() != Qt::ScrollBarAlwaysOff) {
                neededHeight = std::min(neededHeight, clip.height());
                r.setTop(clip.top());
                r.setHeight(neededHeight);
            }
            if (area->horizontalScrollBarPolicy() != Qt::ScrollBarAlwaysOff) {
                neededWidth = std::min(neededWidth, clip.width());
                r.setLeft(clip.left());
                r.setWidth(neededWidth);
            }
        }
        r &= clip;
        if (p->isWindow())
            break;
    }
    return r.width() >= neededWidth && r.height() >= neededHeight;
}

// Needed width of a combo box's current text against its text field.
inline bool comboTextFits(const QComboBox *combo)
{
    if (combo->isEditable() || combo->currentText().isEmpty())
        return true; // an editable field scrolls its text
    QStyleOptionComboBox option;
    option.initFrom(combo);
    option.editable = false;
    option.currentText = combo->currentText();
    option.currentIcon = combo->itemIcon(combo->currentIndex());
    option.iconSize = combo->iconSize();
    const QRect field = combo->style()->subControlRect(QStyle::CC_ComboBox, &option, QStyle::SC_ComboBoxEditField, combo);
    int needed = combo->fontMetrics().horizontalAdvance(combo->currentText());
    if (!option.currentIcon.isNull())
        needed += option.iconSize.width() + 4;
    return needed <= field.width();
}

inline void checkWidget(QWidget *w, QStringList &problems)
{
    QString text;
    if (const auto *label = qobject_cast<QLabel *>(w))
        text = label->text();
    else if (const auto *button = qobject_cast<QAbstractButton *>(w))
        text = button->text();
    else if (const auto *combo = qobject_cast<QComboBox *>(w))
        text = combo->currentText();
    else if (const auto *box = qobject_cast<QGroupBox *>(w))
        text = box->title();
    const bool interactive = qobject_cast<QAbstractButton *>(w) || qobject_cast<QComboBox *>(w) ||
                             qobject_cast<QAbstractSpinBox *>(w);
    if ((interactive || !text.isEmpty()) && !reachable(w, w->rect()))
        problems << QStringLiteral("%1: cut off by its parents (%2×%3 px at %4,%5 in the window)")
                        .arg(describeWidget(w, text))
                        .arg(w->width())
                        .arg(w->height())
                        .arg(w->mapTo(w->window(), QPoint(0, 0)).x())
                        .arg(w->mapTo(w->window(), QPoint(0, 0)).y());

    if (auto *label = qobject_cast<QLabel *>(w)) {
        if (label->text().isEmpty() || label->pixmap().cacheKey() != 0)
            return;
        if (label->wordWrap()) {
            const int needed = label->heightForWidth(label->width());
            if (needed > label->height())
                problems << QStringLiteral("%1: wrapped text needs %2 px of height, has %3")
                                .arg(describeWidget(w, text))
                                .arg(needed)
                                .arg(label->height());
        } else if (label->sizeHint().width() > label->width()) {
            problems << QStringLiteral("%1: needs %2 px of width, has %3")
                            .arg(describeWidget(w, text))
                            .arg(label->sizeHint().width())
                            .arg(label->width());
        }
    } else if (auto *button = qobject_cast<QAbstractButton *>(w)) {
        const auto *tool = qobject_cast<QToolButton *>(w);
        if (button->text().isEmpty() || (tool && tool->toolButtonStyle() == Qt::ToolButtonIconOnly))
            return;
        if (button->sizeHint().width() > button->width())
            problems << QStringLiteral("%1: needs %2 px of width, has %3")
                            .arg(describeWidget(w, text))
                            .arg(button->sizeHint().width())
                            .arg(button->width());
    } else if (auto *combo = qobject_cast<QComboBox *>(w)) {
        if (!comboTextFits(combo))
            problems << QStringLiteral("%1: its text does not fit the field (%2 px wide)")
                            .arg(describeWidget(w, text))
                            .arg(combo->width());
    } else if (auto *spin = qobject_cast<QAbstractSpinBox *>(w)) {
        if (spin->minimumSizeHint().width() > spin->width())
            problems << QStringLiteral("%1: needs %2 px of width, has %3")
                            .arg(describeWidget(w, spin->text()))
                            .arg(spin->minimumSizeHint().width())
                            .arg(spin->width());
    } else if (auto *box = qobject_cast<QGroupBox *>(w)) {
        const int needed = box->fontMetrics().horizontalAdvance(box->title()) + (box->isCheckable() ? 24 : 8);
        if (!box->title().isEmpty() && needed > box->width())
            problems << QStringLiteral("%1: title needs %2 px, has %3")
                            .arg(describeWidget(w, text))
                            .arg(needed)
                            .arg(box->width());
    } else if (auto *header = qobject_cast<QHeaderView *>(w)) {
        if (!header->model())
            return;
        for (int i = 0; i < header->count(); ++i) {
            if (header->isSectionHidden(i) || header->sectionSize(i) == 0)
                continue;
            const QString title = header->model()->headerData(i, header->orientation()).toString();
            if (header->sectionSizeHint(i) > header->sectionSize(i))
                problems << QStringLiteral("%1: section “%2” needs %3 px, has %4")
                                .arg(describeWidget(w))
                                .arg(title)
                                .arg(header->sectionSizeHint(i))
                                .arg(header->sectionSize(i));
        }
    } else if (auto *tabs = qobject_cast<QTabBar *>(w)) {
        for (int i = 0; i < tabs->count(); ++i) {
            const int needed = tabs->fontMetrics().horizontalAdvance(tabs->tabText(i));
            if (tabs->tabRect(i).width() < needed)
                problems << QStringLiteral("%1: tab “%2” is %3 px, its text %4")
                                .arg(describeWidget(w))
                                .arg(tabs->tabText(i))
                                .arg(tabs->tabRect(i).width())
                                .arg(needed);
        }
    } else if (auto *plot = qobject_cast<QCustomPlot *>(w)) {
        for (QCPAxisRect *axes : plot->axisRects())
            if (!plot->rect().contains(axes->outerRect()) || !reachable(plot, axes->outerRect()))
                problems << QStringLiteral("%1: its axes (%2,%3 %4×%5 of a %6×%7 plot, %8 of it in view) cannot all be seen")
                                .arg(describeWidget(w))
                                .arg(axes->outerRect().x())
                                .arg(axes->outerRect().y())
                                .arg(axes->outerRect().width())
                                .arg(axes->outerRect().height())
                                .arg(plot->width())
                                .arg(plot->height())
                                .arg(QStringLiteral("%1×%2").arg(plot->visibleRegion().boundingRect().width()).arg(plot->visibleRegion().boundingRect().height()));
        // An axis label is centred on its axis: it must not run past the plot's edges.
        for (QCPAxisRect *axes : plot->axisRects())
            for (QCPAxis *axis : axes->axes()) {
                if (!axis->visible() || axis->label().isEmpty())
                    continue;
                const QRect bounds = QFontMetrics(axis->labelFont()).boundingRect(QRect(), Qt::TextDontClip, axis->label());
                const bool vertical = axis->orientation() == Qt::Vertical;
                const int centre = vertical ? axes->center().y() : axes->center().x();
                const int room = 2 * std::min(centre, (vertical ? plot->height() : plot->width()) - centre);
                if (bounds.width() > room)
                    problems << QStringLiteral("%1: axis label “%2” is %3 px long, %4 px fit")
                                    .arg(describeWidget(w))
                                    .arg(QString(axis->label()).replace(QLatin1Char('\n'), QLatin1Char(' ')))
                                    .arg(bounds.width())
                                    .arg(room);
            }
        if (plot->legend && plot->legend->visible() && plot->legend->itemCount() > 0) {
            const QRect legend = plot->legend->outerRect();
            const QSize needed = plot->legend->minimumOuterSizeHint();
            if (!plot->rect().contains(legend) || !reachable(plot, legend) || legend.width() < needed.width() ||
                legend.height() < needed.height())
                problems << QStringLiteral("%1: its legend (%2,%3 %4×%5, needs %6×%7, of a %8×%9 plot) cannot all be seen")
                                .arg(describeWidget(w))
                                .arg(legend.x())
                                .arg(legend.y())
                                .arg(legend.width())
                                .arg(legend.height())
                                .arg(needed.width())
                                .arg(needed.height())
                                .arg(plot->width())
                                .arg(plot->height());
        }
    }
}

// Every problem of the visible widgets under `root`.
inline QStringList clippedTexts(QWidget *root)
{
    QStringList problems;
    QList<QWidget *> widgets = root->findChildren<QWidget *>();
    widgets.prepend(root);
    for (QWidget *w : widgets)
        if (w->isVisible())
            checkWidget(w, problems);
    return problems;
}

} // namespace loco::testsupport
