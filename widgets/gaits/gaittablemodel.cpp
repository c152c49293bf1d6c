// SPDX-License-Identifier: GPL-3.0-or-later
#include "gaittablemodel.h"

#include "document/gaitcommands.h"
#include "document/studiodocument.h"
#include "document/wavegait.h"
#include "failures/failuremapplot.h"
#include "gaitmeasurer.h"

#include <QApplication>
#include <QFont>
#include <QPalette>
#include <QStyle>

#include <cmath>
#include <numbers>

namespace loco {

namespace {

constexpr double kDegreesPerRadian = 180.0 / std::numbers::pi;

bool isNumericColumn(int column)
{
    switch (column) {
    case GaitTableModel::DxColumn:
    case GaitTableModel::HeadingColumn:
    case GaitTableModel::HealthyColumn:
    case GaitTableModel::WorstColumn:
    case GaitTableModel::MeanColumn:
    case GaitTableModel::ScenariosColumn:
    case GaitTableModel::BudgetColumn:
    case GaitTableModel::RobotColumn: return true;
    default: return false;
    }
}

// Which columns come from the healthy run and which from the scenarios.
bool isHealthyColumn(int column)
{
    return column == GaitTableModel::DxColumn || column == GaitTableModel::HeadingColumn
           || column == GaitTableModel::HealthyColumn;
}

bool isScenarioColumn(int column)
{
    return column == GaitTableModel::WorstColumn || column == GaitTableModel::MeanColumn
           || column == GaitTableModel::ScenariosColumn;
}

QVariant finite(double value)
{
    return std::isfinite(value) ? QVariant(value) : QVariant();
}

// `value` with `decimals` digits, never "-0.0" for a value that rounds to zero.
QString fixed(double value, int decimals)
{
    if (std::abs(value) < 0.5 * std::pow(10.0, -decimals))
        value = 0.0;
    return QString::number(value, 'f', decimals);
}

} // namespace

GaitTableModel::GaitTableModel(StudioDocument *document, const GaitMeasurer *measurer, QObject *parent)
    : QAbstractTableModel(parent), m_document(document), m_measurer(measurer)
{
    connect(m_document, &StudioDocument::gaitsChanged, this, &GaitTableModel::reload);
    // Whether a gait fits depends on the organism too; the wave on both
    // the organism and the physics.
    connect(m_document, &StudioDocument::organismChanged, this, &GaitTableModel::reload);
    connect(m_document, &StudioDocument::settingsChanged, this, &GaitTableModel::waveChanged);
    connect(m_document, &StudioDocument::resultsChanged, this, &GaitTableModel::resultsChanged);
    if (m_measurer)
        connect(m_measurer, &GaitMeasurer::busyChanged, this, &GaitTableModel::resultsChanged);
    reload();
}

void GaitTableModel::reload()
{
    beginResetModel();
    m_wave = m_document->builtInWave();
    m_keys.clear();
    if (m_wave)
        m_keys.push_back(gaitKey(m_wave->gait));
    for (const NamedGait &named : m_document->gaits())
        m_keys.push_back(gaitKey(named.gait));
    endResetModel();
}

// A physics or weight edit changes only the wave's row: no reset (that
// would drop an edit in progress and the scroll position).
void GaitTableModel::waveChanged()
{
    auto wave = m_document->builtInWave();
    if (wave.has_value() != m_wave.has_value() || m_keys.empty()) {
        reload();
        return;
    }
    if (!wave)
        return;
    const QByteArray key = gaitKey(wave->gait);
    m_wave = std::move(wave);
    if (key == m_keys.front())
        return;
    m_keys.front() = key;
    Q_EMIT dataChanged(index(0, 0), index(0, ColumnCount - 1));
}

void GaitTableModel::resultsChanged()
{
    if (rowCount() > 0)
        Q_EMIT dataChanged(index(0, 0), index(rowCount() - 1, ColumnCount - 1));
}

bool GaitTableModel::hasWaveRow() const
{
    return m_wave.has_value();
}

int GaitTableModel::gaitIndexOf(int row) const
{
    const int index = row - (hasWaveRow() ? 1 : 0);
    return index >= 0 && index < static_cast<int>(m_document->gaits().size()) ? index : -1;
}

int GaitTableModel::rowOfGait(int gaitIndex) const
{
    if (gaitIndex < 0 || gaitIndex >= static_cast<int>(m_document->gaits().size()))
        return hasWaveRow() ? 0 : -1;
    return gaitIndex + (hasWaveRow() ? 1 : 0);
}

const NamedGait *GaitTableModel::namedGaitAt(int row) const
{
    if (row < 0 || row >= rowCount())
        return nullptr;
    const int gait = gaitIndexOf(row);
    return gait < 0 ? &*m_wave : &m_document->gaits()[static_cast<std::size_t>(gait)];
}

const GaitResults *GaitTableModel::resultsAt(int row) const
{
    return row >= 0 && row < static_cast<int>(m_keys.size()) ? m_document->results(m_keys[static_cast<std::size_t>(row)])
                                                            : nullptr;
}

int GaitTableModel::rowCount(const QModelIndex &parent) const
{
    return parent.isValid() ? 0 : static_cast<int>(m_document->gaits().size()) + (hasWaveRow() ? 1 : 0);
}

int GaitTableModel::columnCount(const QModelIndex &parent) const
{
    return parent.isValid() ? 0 : ColumnCount;
}

Qt::ItemFlags GaitTableModel::flags(const QModelIndex &index) const
{
    Qt::ItemFlags f = QAbstractTableModel::flags(index);
    if (index.isValid() && index.column() == NameColumn && gaitIndexOf(index.row()) >= 0)
        f |= Qt::ItemIsEditable;
    return f;
}

bool GaitTableModel::setData(const QModelIndex &index, const QVariant &value, int role)
{
    const int gait = index.isValid() ? gaitIndexOf(index.row()) : -1;
    const QString name = value.toString().trimmed();
    if (role != Qt::EditRole || index.column() != NameColumn || gait < 0 || name.isEmpty()
        || name == m_document->gaits()[static_cast<std::size_t>(gait)].name)
        return false;
    const QString before = m_document->gaits()[static_cast<std::size_t>(gait)].name;
    m_document->undoStack()->push(new RenameGaitCommand(m_document, gait, name, [before, name] {
        return tr("Rename gait “%1” to “%2”").arg(before, name);
    }));
    return true;
}

QVariant GaitTableModel::value(int row, int column) const
{
    const NamedGait *named = namedGaitAt(row);
    if (!named)
        return {};
    const Gait &gait = named->gait;
    const GaitResults *results = resultsAt(row);
    const HealthyRun *healthy = results && results->healthy ? &*results->healthy : nullptr;
    const ScenarioFitness *scenarios = results && results->scenarios ? &*results->scenarios : nullptr;
    switch (column) {
    case NameColumn: return gaitIndexOf(row) < 0 ? builtInWaveName() : named->name;
    case KindColumn: return QString::fromUtf8(cpgKindName(gait.kind));
    case DxColumn: return healthy ? finite(healthy->dx) : QVariant();
    case HeadingColumn: return healthy ? finite(healthy->heading * kDegreesPerRadian) : QVariant();
    case HealthyColumn: return healthy ? finite(healthy->fitness) : QVariant();
    case WorstColumn: return scenarios ? finite(scenarios->worst()) : QVariant();
    case MeanColumn: return scenarios ? finite(scenarios->mean()) : QVariant();
    case ScenariosColumn: return scenarios ? QVariant(static_cast<double>(scenarios->scenarios.size())) : QVariant();
    case MethodColumn: {
        QString method = QString::fromStdString(gait.provenance.method);
        if (method.isEmpty())
            method = tr("unknown");
        if (gait.provenance.seed)
            method = tr("%1, seed %2").arg(method).arg(*gait.provenance.seed);
        return method;
    }
    case BudgetColumn: {
        const auto budget = trueEvaluationsOf(gait);
        return budget ? QVariant(static_cast<double>(*budget)) : QVariant();
    }
    case RobotColumn: return results && results->robot ? finite(results->robot->dx) : QVariant();
    default: return {};
    }
}

QVariant GaitTableModel::display(int row, int column) const
{
    const QVariant v = value(row, column);
    if (!v.isValid()) {
        const bool pending = m_measurer && m_measurer->isPending(m_keys[static_cast<std::size_t>(row)]);
        return pending && (isHealthyColumn(column) || isScenarioColumn(column)) ? QStringLiteral("…") : QString();
    }
    switch (column) {
    case DxColumn:
    case RobotColumn: return fixed(v.toDouble(), 3);
    case HeadingColumn: return fixed(v.toDouble(), 1);
    case HealthyColumn:
    case WorstColumn:
    case MeanColumn: return fixed(v.toDouble(), 3);
    case ScenariosColumn: {
        const int count = static_cast<int>(v.toDouble());
        return resultsAt(row)->scenarios->source == ScenarioFitness::Source::Training ? tr("training (%1)").arg(count)
                                                                                      : tr("failure map (%1)").arg(count);
    }
    case BudgetColumn: return QString::number(static_cast<qlonglong>(v.toDouble()));
    default: return v;
    }
}

// The gait's spread over the Optimizer's physics ranges, when they are set
// and it has been measured for them (GaitMeasurer); empty otherwise.
QString GaitTableModel::spreadText(const Gait &gait, const GaitResults &results) const
{
    const OptimizationRequest &request = m_document->settings().request;
    // Measured for other ranges or another seed: not these physics' spread.
    if (!request.simRanges || !results.spread
        || results.spread->physics != request.simRanges->draw(gait.config, request.seed))
        return {};
    const RangeSpreadResult &s = *results.spread;
    return tr("Over the %n physics drawn from the ranges: mean Δx %1 m, worst %2 m (fitness mean %3, worst %4).",
              nullptr, static_cast<int>(s.physics.size()))
        .arg(s.meanDx, 0, 'f', 3)
        .arg(s.worstDx, 0, 'f', 3)
        .arg(s.meanFitness, 0, 'f', 3)
        .arg(s.worstFitness, 0, 'f', 3);
}

QVariant GaitTableModel::toolTip(int row, int column) const
{
    const NamedGait *named = namedGaitAt(row);
    const Gait &gait = named->gait;
    const bool wave = gaitIndexOf(row) < 0;
    if (!wave && !m_document->gaitFits(gaitIndexOf(row)))
        return tr("Made for another shape: %1 (modules: %2). It can be selected but not played.")
            .arg(QString::fromStdString(gait.organismName))
            .arg(gait.moduleCount);
    const GaitResults *results = resultsAt(row);
    const bool pending = m_measurer && m_measurer->isPending(m_keys[static_cast<std::size_t>(row)]);
    if (!value(row, column).isValid() && pending && (isHealthyColumn(column) || isScenarioColumn(column)))
        return tr("Being simulated in the background…");
    switch (column) {
    case NameColumn:
        if (wave)
            return tr("The thesis's hand-set travelling wave for this robot (c = −3, A = π/5, f = 0.2 Hz): what "
                      "plays when no gait is chosen. It follows the robot's shape and can be pushed to the robot "
                      "like any gait.");
        return {};
    case DxColumn:
    case HeadingColumn:
    case HealthyColumn: {
        if (!results || !results->healthy)
            return {};
        QString tip = tr("The healthy robot over %1 s of gait, %2, with the gait's own physics.")
                          .arg(gait.duration)
                          .arg(QString::fromUtf8(taskName(gait.task)));
        if (results->healthy->unstable)
            tip += QLatin1Char('\n') + tr("The plausibility guard stopped the run: the fitness is that of an unstable run.");
        if (const QString spread = spreadText(gait, *results); !spread.isEmpty())
            tip += QLatin1Char('\n') + spread;
        return tip;
    }
    case WorstColumn:
    case MeanColumn:
    case ScenariosColumn: {
        if (!results || !results->scenarios) {
            return gait.training ? QString()
                                 : tr("Trained on the healthy robot: evaluate it on the failure map (Failures dock) "
                                      "to fill these.");
        }
        const ScenarioFitness &s = *results->scenarios;
        const int count = static_cast<int>(s.scenarios.size());
        QString tip = s.source == ScenarioFitness::Source::Training
                          ? tr("Over the %n scenario(s) it was trained on (%1).", nullptr, count)
                                .arg(gait.training ? QString::fromStdString(gait.training->failures) : QString())
                          : tr("Over the %n scenario(s) of the failure map it was last evaluated on.", nullptr, count);
        if (const int worst = s.worstIndex(); worst >= 0)
            tip += QLatin1Char('\n')
                   + tr("Worst: %1 (%2).")
                         .arg(FailureMapPlot::scenarioDescription(s.scenarios[static_cast<std::size_t>(worst)]))
                         .arg(s.fitness[static_cast<std::size_t>(worst)], 0, 'f', 3);
        return tip;
    }
    case MethodColumn: {
        QString tip = QString::fromStdString(gait.provenance.tool);
        if (!gait.provenance.settings.empty())
            tip += QLatin1Char('\n') + QString::fromStdString(gait.provenance.settings);
        // The score the run recorded: for a trained gait an aggregate over
        // its scenarios, so it stays out of the comparable columns.
        if (gait.fitness) {
            const QString recorded = gait.fitnessUnit == FitnessUnit::Metres
                                         ? tr("%1 m (a format 1 gait: metres)").arg(*gait.fitness, 0, 'f', 4)
                                         : QString::number(*gait.fitness, 'f', 4);
            tip += QLatin1Char('\n')
                   + (gait.training ? tr("Recorded fitness: %1, the %2 over its %n training scenario(s).", nullptr,
                                         static_cast<int>(gait.training->scenarios.size()))
                                          .arg(recorded, QString::fromStdString(gait.training->aggregate))
                                    : tr("Recorded fitness: %1.").arg(recorded));
        }
        return tip;
    }
    case RobotColumn:
        if (results && results->robot)
            return tr("Measured on the robot after a run (Hardware dock); the simulation's Δx is %1 m.")
                .arg(results->healthy ? QString::number(results->healthy->dx, 'f', 3) : tr("not known yet"));
        return tr("No run on the robot recorded: run it from the Hardware dock and record how far it went.");
    default: return {};
    }
}

QVariant GaitTableModel::data(const QModelIndex &index, int role) const
{
    if (!index.isValid() || index.row() >= rowCount())
        return {};
    const int row = index.row();
    const int gaitIndex = gaitIndexOf(row);
    const bool fits = gaitIndex < 0 || m_document->gaitFits(gaitIndex);
    switch (role) {
    case FitsRole: return fits;
    case GaitIndexRole: return gaitIndex;
    case PendingRole: return m_measurer && m_measurer->isPending(m_keys[static_cast<std::size_t>(row)]);
    case SortRole: return value(row, index.column());
    case Qt::EditRole:
        return index.column() == NameColumn && gaitIndex >= 0 ? QVariant(namedGaitAt(row)->name) : QVariant();
    case Qt::DisplayRole: return display(row, index.column());
    case Qt::ToolTipRole: return toolTip(row, index.column());
    case Qt::ForegroundRole:
        if (!fits)
            return QApplication::palette().brush(QPalette::Disabled, QPalette::Text);
        return {};
    case Qt::FontRole:
        if (!fits) {
            QFont font;
            font.setItalic(true);
            return font;
        }
        return {};
    case Qt::DecorationRole:
        if (!fits && index.column() == NameColumn)
            return QApplication::style()->standardIcon(QStyle::SP_MessageBoxWarning);
        return {};
    case Qt::TextAlignmentRole:
        if (isNumericColumn(index.column()) && index.column() != ScenariosColumn)
            return QVariant::fromValue(Qt::AlignRight | Qt::AlignVCenter);
        return {};
    default: return {};
    }
}

QVariant GaitTableModel::headerData(int section, Qt::Orientation orientation, int role) const
{
    if (orientation != Qt::Horizontal)
        return QAbstractTableModel::headerData(section, orientation, role);
    if (role == Qt::DisplayRole) {
        switch (section) {
        case NameColumn: return tr("Name");
        case KindColumn: return tr("CPG");
        case DxColumn: return tr("Δx (m)");
        case HeadingColumn: return tr("Heading (°)");
        case HealthyColumn: return tr("Healthy fitness");
        case WorstColumn: return tr("Worst");
        case MeanColumn: return tr("Mean");
        case ScenariosColumn: return tr("Scenarios");
        case MethodColumn: return tr("Method");
        case BudgetColumn: return tr("Budget");
        case RobotColumn: return tr("Robot Δx (m)");
        default: return {};
        }
    }
    if (role == Qt::ToolTipRole) {
        switch (section) {
        case DxColumn:
            return tr("How far the healthy robot moved along x over the gait's duration (mean over its modules), "
                      "simulated with the gait's own physics.");
        case HeadingColumn: return tr("The healthy robot's heading change over the gait (counter-clockwise positive).");
        case HealthyColumn:
            return tr("Eq. 4.1 on the healthy robot, in module lengths: one simulation of the gait, whatever it "
                      "was trained on, so every row compares.");
        case WorstColumn:
        case MeanColumn:
        case ScenariosColumn:
            return tr("Eq. 4.1 (module lengths) under the gait's scenarios: the failures it was trained on, or for "
                      "a gait trained on the healthy robot those of the failure map it was last evaluated on (each "
                      "over the gait's own duration). The Scenarios column says which and how many.");
        case MethodColumn: return tr("What made the gait, with its seed; the tooltip has every setting and the score the run recorded.");
        case BudgetColumn: return tr("True evaluations (simulations) the run that made the gait spent.");
        case RobotColumn:
            return tr("How far the real robot went with the gait, as recorded in the Hardware dock after a run.");
        default: return {};
        }
    }
    return QAbstractTableModel::headerData(section, orientation, role);
}

QStringList GaitTableModel::exportHeader()
{
    return {QStringLiteral("name"),           QStringLiteral("cpg"),           QStringLiteral("dx_m"),
            QStringLiteral("heading_deg"),    QStringLiteral("healthy_fitness"), QStringLiteral("worst_fitness"),
            QStringLiteral("mean_fitness"),   QStringLiteral("scenarios"),     QStringLiteral("scenario_source"),
            QStringLiteral("duration_s"),     QStringLiteral("method"),        QStringLiteral("seed"),
            QStringLiteral("true_evaluations"), QStringLiteral("robot_dx_m")};
}

QVariantList GaitTableModel::exportRow(int row) const
{
    const NamedGait *named = namedGaitAt(row);
    if (!named)
        return {};
    const Gait &gait = named->gait;
    const GaitResults *results = resultsAt(row);
    const bool scenarios = results && results->scenarios;
    const auto count = [](const QVariant &v) { return v.isValid() ? QVariant(static_cast<qlonglong>(v.toDouble())) : v; };
    return {value(row, NameColumn),
            value(row, KindColumn),
            value(row, DxColumn),
            value(row, HeadingColumn),
            value(row, HealthyColumn),
            value(row, WorstColumn),
            value(row, MeanColumn),
            count(value(row, ScenariosColumn)),
            scenarios ? QVariant(results->scenarios->source == ScenarioFitness::Source::Training ? QStringLiteral("training")
                                                                                                : QStringLiteral("failure-map"))
                      : QVariant(),
            gait.duration,
            QString::fromStdString(gait.provenance.method),
            gait.provenance.seed ? QVariant(QString::number(*gait.provenance.seed)) : QVariant(),
            count(value(row, BudgetColumn)),
            value(row, RobotColumn)};
}

} // namespace loco
