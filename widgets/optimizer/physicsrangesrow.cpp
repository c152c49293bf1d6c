// SPDX-License-Identifier: GPL-3.0-or-later
#include "physicsrangesrow.h"

#include <QComboBox>
#include <QEvent>
#include <QFileDialog>
#include <QBoxLayout>
#include <QLabel>
#include <QMenu>
#include <QMessageBox>
#include <QSpinBox>
#include <QToolButton>

namespace loco {

PhysicsRangesRow::PhysicsRangesRow(QWidget *parent) : QWidget(parent)
{
    // Two lines, so the dock's width need not hold all four.
    auto *lines = new QVBoxLayout(this);
    lines->setContentsMargins(0, 0, 0, 0);
    auto *top = new QHBoxLayout;
    auto *bottom = new QHBoxLayout;
    lines->addLayout(top);
    lines->addLayout(bottom);
    m_summary = new QLabel(this);
    m_summary->setObjectName(QStringLiteral("rangesSummary"));
    m_summary->setWordWrap(true);
    m_button = new QToolButton(this);
    m_button->setObjectName(QStringLiteral("rangesButton"));
    m_button->setPopupMode(QToolButton::InstantPopup);
    auto *menu = new QMenu(m_button);
    m_loadAction = menu->addAction(QString(), this, &PhysicsRangesRow::chooseFile);
    m_clearAction = menu->addAction(QString(), this, &PhysicsRangesRow::clear);
    m_button->setMenu(menu);
    m_samples = new QSpinBox(this);
    m_samples->setObjectName(QStringLiteral("rangesSamplesSpin"));
    m_samples->setRange(1, PhysicsRanges::kMaxSamples);
    m_aggregate = new QComboBox(this);
    m_aggregate->setObjectName(QStringLiteral("rangesAggregateCombo"));
    m_aggregate->setSizeAdjustPolicy(QComboBox::AdjustToContents); // "mean" is longer in Czech
    m_aggregate->addItem(QString(), QStringLiteral("mean"));
    m_aggregate->addItem(QString(), QStringLiteral("worst"));
    top->addWidget(m_summary, 1);
    top->addWidget(m_button);
    bottom->addWidget(m_samples);
    bottom->addWidget(m_aggregate, 1);
    connect(m_samples, &QSpinBox::valueChanged, this, [this] { edited(QStringLiteral("sim_ranges.samples")); });
    connect(m_aggregate, &QComboBox::currentIndexChanged, this,
            [this] { edited(QStringLiteral("sim_ranges.aggregate")); });
    retranslate();
    showRanges();
}

std::optional<PhysicsRanges> PhysicsRangesRow::ranges() const
{
    return m_ranges;
}

void PhysicsRangesRow::setRanges(const std::optional<PhysicsRanges> &ranges)
{
    m_ranges = ranges;
    showRanges();
}

Result<void> PhysicsRangesRow::loadFile(const QString &path)
{
    auto loaded = loadPhysicsRangesFile(path.toStdString());
    if (!loaded)
        return loaded.error();
    m_ranges = std::move(*loaded);
    showRanges();
    Q_EMIT changed(QStringLiteral("sim_ranges"));
    return success();
}

void PhysicsRangesRow::clear()
{
    if (!m_ranges)
        return;
    m_ranges.reset();
    showRanges();
    Q_EMIT changed(QStringLiteral("sim_ranges.clear"));
}

void PhysicsRangesRow::chooseFile()
{
    const QString path = QFileDialog::getOpenFileName(this, tr("Load Physics Ranges"), QString(),
                                                      tr("Physics ranges (*.json);;All files (*)"));
    if (path.isEmpty())
        return;
    if (auto loaded = loadFile(path); !loaded)
        QMessageBox::warning(this, tr("Physics Ranges"),
                             tr("The ranges file cannot be used:\n%1").arg(QString::fromStdString(loaded.error().toString())));
}

void PhysicsRangesRow::edited(const QString &field)
{
    if (m_updating || !m_ranges)
        return;
    m_ranges->samples = m_samples->value();
    m_ranges->aggregate = rangesAggregateFromName(m_aggregate->currentData().toString().toStdString())
                              .value_or(PhysicsRanges::Aggregate::Mean);
    showRanges();
    Q_EMIT changed(field);
}

void PhysicsRangesRow::showRanges()
{
    m_updating = true;
    m_samples->setEnabled(m_ranges.has_value());
    m_aggregate->setEnabled(m_ranges.has_value());
    m_clearAction->setEnabled(m_ranges.has_value());
    if (m_ranges) {
        m_samples->setValue(m_ranges->samples);
        m_aggregate->setCurrentIndex(m_aggregate->findData(QString::fromLatin1(rangesAggregateName(m_ranges->aggregate).data())));
        QStringList fields, intervals;
        for (const PhysicsRange &r : m_ranges->ranges) {
            fields.append(QString::fromStdString(r.field));
            intervals.append(QStringLiteral("%1 %2–%3").arg(QString::fromStdString(r.field)).arg(r.low).arg(r.high));
        }
        m_summary->setText(fields.join(QStringLiteral(", ")));
        m_summary->setToolTip(tr("Every candidate runs under %n physics drawn from these ranges around the values "
                                 "above; its fitness is their mean or worst:\n%1",
                                 nullptr, m_ranges->samples)
                                  .arg(intervals.join(QLatin1Char('\n'))));
    } else {
        m_summary->setText(tr("none"));
        m_summary->setToolTip(tr("Every candidate runs under the physics above alone"));
    }
    m_updating = false;
}

void PhysicsRangesRow::retranslate()
{
    m_button->setText(tr("Ranges…"));
    m_button->setToolTip(tr("Train across physics ranges: a robot that differs from the simulator"));
    m_loadAction->setText(tr("&Load Ranges File…"));
    m_clearAction->setText(tr("&Clear Ranges"));
    m_samples->setToolTip(tr("Physics drawn per run from the ranges (k)"));
    m_aggregate->setItemText(0, tr("mean"));
    m_aggregate->setItemText(1, tr("worst"));
    m_aggregate->setToolTip(tr("A candidate's fitness over the drawn physics: their mean or the worst"));
    showRanges();
}

void PhysicsRangesRow::changeEvent(QEvent *event)
{
    if (event->type() == QEvent::LanguageChange)
        retranslate();
    QWidget::changeEvent(event);
}

} // namespace loco
