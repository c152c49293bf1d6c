#include "gaittablemodel.h"

#include "studiodocument.h"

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

int GaitTableModel::rowCount(const QModelIndex &parent) const
{
    return parent.isValid() ? 0 : static_cast<int>(m_document->gaits().size());
}

int GaitTableModel::columnCount(const QModelIndex &parent) const
{
    return parent.isValid() ? 0 : ColumnCount;
}

QVariant GaitTableModel::data(const QModelIndex &index, int role) const
{
    if (!index.isValid() || index.row() >= rowCount())
        return {};
    const NamedGait &named = m_document->gaits()[static_cast<std::size_t>(index.row())];
    const Gait &gait = named.gait;
    const bool fits = m_document->gaitFits(index.row());
    switch (role) {
    case FitsRole: return fits;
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
