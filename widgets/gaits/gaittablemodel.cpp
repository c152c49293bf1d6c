#include "gaittablemodel.h"

#include "document/gaitcommands.h"
#include "document/studiodocument.h"
#include "document/wavegait.h"

#include "cpg/travellingwave.h"

#include <QApplication>
#include <QFont>
#include <QPalette>
#include <QStyle>

namespace loco {

GaitTableModel::GaitTableModel(StudioDocument *document, QObject *parent)
    : QAbstractTableModel(parent), m_document(document)
{
    connect(m_document, &StudioDocument::gaitsChanged, this, &GaitTableModel::reload);
    // Whether a gait fits depends on the organism too.
    connect(m_document, &StudioDocument::organismChanged, this, &GaitTableModel::reload);
}

void GaitTableModel::reload()
{
    beginResetModel();
    endResetModel();
}

bool GaitTableModel::hasWaveRow() const
{
    return m_document->organism().has_value();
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

int GaitTableModel::rowCount(const QModelIndex &parent) const
{
    return parent.isValid() ? 0 : static_cast<int>(m_document->gaits().size()) + (hasWaveRow() ? 1 : 0);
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

// The built-in wave: the thesis's hand-set wave for this robot, unscored.
QVariant GaitTableModel::waveData(const QModelIndex &index, int role) const
{
    switch (role) {
    case FitsRole: return true;
    case GaitIndexRole: return -1;
    case Qt::DisplayRole:
        switch (index.column()) {
        case NameColumn: return builtInWaveName();
        case KindColumn: return QString::fromUtf8(cpgKindName(CpgKind::Sine));
        case FitnessColumn: return tr("not scored");
        case OriginColumn:
            return QString::fromStdString(waveProvenance(kForwardWave.c, kForwardWave.amplitude, kForwardWave.frequency));
        }
        return {};
    case Qt::ToolTipRole:
        return tr("The thesis's hand-set travelling wave for this robot (c = −3, A = π/5, f = 0.2 Hz): what plays "
                  "when no gait is chosen. It follows the robot's shape and can be pushed to the robot like any gait.");
    case Qt::TextAlignmentRole:
        if (index.column() == FitnessColumn)
            return QVariant::fromValue(Qt::AlignRight | Qt::AlignVCenter);
        return {};
    default: return {};
    }
}

int GaitTableModel::columnCount(const QModelIndex &parent) const
{
    return parent.isValid() ? 0 : ColumnCount;
}

QVariant GaitTableModel::data(const QModelIndex &index, int role) const
{
    if (!index.isValid() || index.row() >= rowCount())
        return {};
    const int gaitIndex = gaitIndexOf(index.row());
    if (gaitIndex < 0)
        return waveData(index, role);
    const NamedGait &named = m_document->gaits()[static_cast<std::size_t>(gaitIndex)];
    const Gait &gait = named.gait;
    const bool fits = m_document->gaitFits(gaitIndex);
    switch (role) {
    case FitsRole: return fits;
    case GaitIndexRole: return gaitIndex;
    case Qt::EditRole:
        return index.column() == NameColumn ? QVariant(named.name) : QVariant();
    case Qt::DisplayRole:
        switch (index.column()) {
        case NameColumn: return named.name;
        case KindColumn: return QString::fromUtf8(cpgKindName(gait.kind));
        case FitnessColumn:
            if (!gait.fitness)
                return tr("not scored");
            // A format 1 gait's fitness counted metres: say so rather than mix scales.
            return gait.fitnessUnit == FitnessUnit::Metres ? tr("%1 (m, old)").arg(*gait.fitness, 0, 'f', 4)
                                                           : QString::number(*gait.fitness, 'f', 4);
        case OriginColumn: {
            QString origin = QString::fromStdString(gait.provenance.method);
            if (origin.isEmpty())
                origin = tr("unknown");
            if (gait.provenance.seed)
                origin = tr("%1, seed %2").arg(origin).arg(*gait.provenance.seed);
            return origin;
        }
        }
        return {};
    case Qt::ToolTipRole:
        if (!fits)
            return tr("Made for another shape: %1 (modules: %2). It can be selected but not played.")
                .arg(QString::fromStdString(gait.organismName))
                .arg(gait.moduleCount);
        if (index.column() == FitnessColumn)
            return tr("%1 over %2 s%3; distance in %4")
                .arg(QString::fromUtf8(taskName(gait.task)))
                .arg(gait.duration)
                .arg(gait.failures.isHealthy()
                         ? QString()
                         : tr(", failures %1").arg(QString::fromStdString(gait.failures.toString())))
                .arg(gait.fitnessUnit == FitnessUnit::Metres
                         ? tr("metres (a gait from before fitness counted module lengths; simulate it to score it again)")
                         : tr("module lengths"));
        if (index.column() == OriginColumn && !gait.provenance.settings.empty())
            return QString::fromStdString(gait.provenance.tool + "\n" + gait.provenance.settings);
        return {};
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
        if (index.column() == FitnessColumn)
            return QVariant::fromValue(Qt::AlignRight | Qt::AlignVCenter);
        return {};
    default: return {};
    }
}

QVariant GaitTableModel::headerData(int section, Qt::Orientation orientation, int role) const
{
    if (orientation != Qt::Horizontal || role != Qt::DisplayRole)
        return QAbstractTableModel::headerData(section, orientation, role);
    switch (section) {
    case NameColumn: return tr("Name");
    case KindColumn: return tr("CPG");
    case FitnessColumn: return tr("Fitness (Eq. 4.1)");
    case OriginColumn: return tr("Origin");
    default: return {};
    }
}

} // namespace loco
