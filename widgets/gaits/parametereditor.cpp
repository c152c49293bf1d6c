// SPDX-License-Identifier: GPL-3.0-or-later
#include "parametereditor.h"

#include "document/gaitcommands.h"
#include "document/studiodocument.h"

#include <QEvent>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QLocale>
#include <QPushButton>
#include <QSignalBlocker>
#include <QTableWidget>
#include <QVBoxLayout>

#include <cmath>

namespace loco {

namespace {

QString formatNumber(double v)
{
    return QLocale().toString(v, 'g', 6);
}

// Users type in their locale or with a dot; both are understood.
std::optional<double> parseNumber(const QString &text)
{
    bool ok = false;
    double v = QLocale().toDouble(text.trimmed(), &ok);
    if (!ok)
        v = QLocale::c().toDouble(text.trimmed(), &ok);
    return ok ? std::optional<double>(v) : std::nullopt;
}

} // namespace

ParameterEditor::ParameterEditor(StudioDocument *document, QWidget *parent) : QWidget(parent), m_document(document)
{
    m_title = new QLabel(this);
    m_table = new QTableWidget(0, ColumnCount, this);
    m_table->verticalHeader()->hide();
    m_table->horizontalHeader()->setSectionResizeMode(QHeaderView::Stretch);
    m_table->setSelectionMode(QAbstractItemView::SingleSelection);
    m_status = new QLabel(this);
    m_status->setWordWrap(true);
    m_apply = new QPushButton(this);
    m_revert = new QPushButton(this);
    connect(m_apply, &QPushButton::clicked, this, &ParameterEditor::applyAsNewGait);
    connect(m_revert, &QPushButton::clicked, this, &ParameterEditor::revert);
    connect(m_table, &QTableWidget::itemChanged, this, &ParameterEditor::itemEdited);

    auto *buttons = new QHBoxLayout;
    buttons->addStretch();
    buttons->addWidget(m_revert);
    buttons->addWidget(m_apply);
    auto *layout = new QVBoxLayout(this);
    layout->addWidget(m_title);
    layout->addWidget(m_table, 1);
    layout->addWidget(m_status);
    layout->addLayout(buttons);

    connect(m_document, &StudioDocument::currentGaitChanged, this, &ParameterEditor::loadCurrentGait);
    const auto reloadIfChanged = [this] {
        // Keep the user's edits when only other gaits changed.
        const auto shown = shownGait();
        if (shown && m_source && shown->name == m_source->name && shown->gait.parameters == m_original)
            return;
        loadCurrentGait();
    };
    connect(m_document, &StudioDocument::gaitsChanged, this, reloadIfChanged);
    connect(m_document, &StudioDocument::organismChanged, this, reloadIfChanged); // the wave follows the shape
    // The built-in wave carries the document's physics: an edited copy keeps
    // the physics it played with, and the user's edits stay.
    connect(m_document, &StudioDocument::settingsChanged, this, [this] {
        if (auto shown = shownGait(); shown && m_source && shown->name == m_source->name
                                      && shown->gait.parameters == m_original)
            m_source = std::move(shown);
    });
    // Edits of another document's gait mean nothing for this one.
    connect(m_document, &StudioDocument::documentReplaced, this, &ParameterEditor::loadCurrentGait);
    retranslate();
    loadCurrentGait();
}

// The gait the user chose (a gait for another robot too), else the
// built-in wave: what the played scene offers as the choice.
std::optional<NamedGait> ParameterEditor::shownGait() const
{
    const auto scene = m_document->playedScene();
    if (!scene)
        return std::nullopt;
    return scene->chosen();
}

void ParameterEditor::loadCurrentGait()
{
    m_source = shownGait();
    m_specs.clear();
    m_original.clear();
    if (m_source) {
        const Gait &gait = m_source->gait;
        m_specs = cpgParameterSpecs(gait.kind, gait.moduleCount);
        // A gait whose layout does not match its kind is shown empty, not guessed at.
        if (m_specs.size() == gait.parameters.size())
            m_original = gait.parameters;
        else
            m_specs.clear();
    }
    m_values = m_original;

    const QSignalBlocker blocker(m_table);
    m_table->setRowCount(static_cast<int>(m_specs.size()));
    for (int row = 0; row < static_cast<int>(m_specs.size()); ++row) {
        const ParameterSpec &s = m_specs[static_cast<std::size_t>(row)];
        auto readOnly = [](const QString &text) {
            auto *item = new QTableWidgetItem(text);
            item->setFlags(Qt::ItemIsEnabled | Qt::ItemIsSelectable);
            return item;
        };
        // The unit next to the name: the value, lower and upper columns share it.
        const QString name = QString::fromStdString(s.name);
        m_table->setItem(row, NameColumn,
                         readOnly(s.unit.empty() ? name : QStringLiteral("%1 (%2)").arg(name, QString::fromStdString(s.unit))));
        m_table->setItem(row, LowerColumn, readOnly(formatNumber(s.lower)));
        m_table->setItem(row, UpperColumn, readOnly(formatNumber(s.upper)));
        auto *value = new QTableWidgetItem;
        value->setFlags(Qt::ItemIsEnabled | Qt::ItemIsSelectable | Qt::ItemIsEditable);
        m_table->setItem(row, ValueColumn, value);
        showValue(row);
    }
    m_status->clear();
    retranslate();
}

bool ParameterEditor::accept(int row, double value, QString *reason) const
{
    const ParameterSpec &s = m_specs[static_cast<std::size_t>(row)];
    if (std::isfinite(value) && value >= s.lower && value <= s.upper)
        return true;
    if (reason)
        *reason = tr("%1 = %2 refused: outside [%3, %4].")
                      .arg(QString::fromStdString(s.name), formatNumber(value), formatNumber(s.lower),
                           formatNumber(s.upper));
    return false;
}

bool ParameterEditor::setValue(int row, double value)
{
    if (row < 0 || row >= parameterCount())
        return false;
    QString reason;
    if (!accept(row, value, &reason)) {
        markRefused(row, reason);
        return false;
    }
    m_values[static_cast<std::size_t>(row)] = value;
    showValue(row);
    m_status->clear();
    updateState();
    return true;
}

void ParameterEditor::itemEdited(QTableWidgetItem *item)
{
    if (item->column() != ValueColumn)
        return;
    const int row = item->row();
    const auto parsed = parseNumber(item->text());
    if (!parsed) {
        markRefused(row, tr("%1: '%2' is not a number.")
                             .arg(QString::fromStdString(m_specs[static_cast<std::size_t>(row)].name), item->text()));
        return;
    }
    setValue(row, *parsed);
}

void ParameterEditor::showValue(int row)
{
    QTableWidgetItem *item = m_table->item(row, ValueColumn);
    const QSignalBlocker blocker(m_table);
    const auto k = static_cast<std::size_t>(row);
    item->setText(formatNumber(m_values[k]));
    item->setData(Qt::BackgroundRole, QVariant());
    item->setToolTip(QString());
    QFont font = item->font();
    font.setBold(m_values[k] != m_original[k]); // edited values stand out
    item->setFont(font);
}

void ParameterEditor::markRefused(int row, const QString &reason)
{
    showValue(row); // back to the last accepted value
    QTableWidgetItem *item = m_table->item(row, ValueColumn);
    const QSignalBlocker blocker(m_table);
    item->setData(Qt::BackgroundRole, QColor(255, 200, 200));
    item->setToolTip(reason);
    m_status->setText(reason);
    Q_EMIT valueRefused(row, reason);
}

int ParameterEditor::applyAsNewGait()
{
    if (!m_source || m_specs.empty())
        return -1;
    const NamedGait source = *m_source;
    NamedGait edited{tr("%1 (edited)").arg(source.name), source.gait};
    edited.gait.parameters = m_values;
    // Its old score was for other parameters; the provenance says what changed.
    edited.gait.fitness.reset();
    std::string changes;
    for (std::size_t i = 0; i < m_values.size(); ++i)
        if (m_values[i] != m_original[i])
            changes += (changes.empty() ? "" : ",") + m_specs[i].name + "=" + QString::number(m_values[i], 'g', 17).toStdString();
    edited.gait.provenance.method = source.gait.provenance.method + " (hand-edited)";
    edited.gait.provenance.settings = "edited from '" + source.name.toStdString() + "': " + changes
                                      + (source.gait.provenance.settings.empty() ? "" : "; " + source.gait.provenance.settings);
    const QString name = edited.name;
    auto *command = new AddGaitCommand(m_document, std::move(edited), [name] { return tr("Add gait “%1”").arg(name); });
    const int index = command->index();
    m_document->undoStack()->push(command); // adds it and makes it current
    return index;
}

void ParameterEditor::revert()
{
    m_values = m_original;
    for (int row = 0; row < parameterCount(); ++row)
        showValue(row);
    m_status->clear();
    updateState();
}

void ParameterEditor::updateState()
{
    const bool hasGait = !m_specs.empty();
    m_apply->setEnabled(hasGait);
    m_revert->setEnabled(isModified());
    m_table->setEnabled(hasGait);
}

void ParameterEditor::retranslate()
{
    m_table->setHorizontalHeaderLabels({tr("Parameter"), tr("Value"), tr("Lower"), tr("Upper")});
    if (m_specs.empty())
        m_title->setText(!m_source ? tr("No gait selected.") : tr("This gait's parameters cannot be shown."));
    else
        m_title->setText(tr("%1 — %2 CPG, parameters: %3")
                             .arg(m_source->name, QString::fromUtf8(cpgKindName(m_source->gait.kind)))
                             .arg(parameterCount()));
    m_apply->setText(tr("Apply as new gait"));
    m_apply->setToolTip(tr("Add the edited parameters as a new gait and select it; the original stays."));
    m_revert->setText(tr("Revert"));
    updateState();
}

void ParameterEditor::changeEvent(QEvent *event)
{
    if (event->type() == QEvent::LanguageChange)
        retranslate();
    QWidget::changeEvent(event);
}

} // namespace loco
