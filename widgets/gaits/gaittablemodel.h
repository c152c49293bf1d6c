// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "document/namedgait.h"

#include <QAbstractTableModel>
#include <QByteArray>

#include <optional>
#include <vector>

namespace loco {

class GaitMeasurer;
class StudioDocument;
struct GaitResults;

// The document's gaits as a table a researcher can compare: per gait the
// healthy robot's Δx, heading change and fitness, the worst and mean fitness
// over its scenarios (those it was trained on, or the failure map's), the
// method, the budget and the real robot's measured Δx; with physics ranges
// set in the Optimizer dock, the Δx tooltips add the gait's mean and worst
// Δx over the physics they draw. The simulated values
// are the document's results (GaitMeasurer fills them in the background);
// a cell still being simulated says so. Gaits made for another shape stay
// listed but greyed, with a warning icon and a tooltip (FitsRole). For a
// valid robot the first row is the built-in travelling wave, what plays when
// no gait is chosen (GaitIndexRole -1). Names can be edited; a rename is an
// undo step. SortRole gives numbers for the numeric columns (and nothing for
// an unknown value); exportRow() gives a row's values for CSV.
class GaitTableModel final : public QAbstractTableModel
{
    Q_OBJECT
    Q_DISABLE_COPY_MOVE(GaitTableModel)

public:
    enum Column {
        NameColumn,
        KindColumn,
        DxColumn,
        HeadingColumn,
        HealthyColumn,
        WorstColumn,
        MeanColumn,
        ScenariosColumn,
        MethodColumn,
        BudgetColumn,
        RobotColumn,
        ColumnCount
    };
    static constexpr int FitsRole = Qt::UserRole + 1;      // bool: made for the current organism
    static constexpr int GaitIndexRole = Qt::UserRole + 2; // int: index in the document's gaits, -1: the wave
    static constexpr int SortRole = Qt::UserRole + 3;      // double for numeric columns, QString otherwise; invalid: none
    static constexpr int PendingRole = Qt::UserRole + 4;   // bool: the row's values are being simulated

    // `measurer` (may be null) tells which rows are still being simulated.
    GaitTableModel(StudioDocument *document, const GaitMeasurer *measurer, QObject *parent = nullptr);

    int rowCount(const QModelIndex &parent = {}) const override;
    int columnCount(const QModelIndex &parent = {}) const override;
    QVariant data(const QModelIndex &index, int role = Qt::DisplayRole) const override;
    QVariant headerData(int section, Qt::Orientation orientation, int role = Qt::DisplayRole) const override;
    Qt::ItemFlags flags(const QModelIndex &index) const override;
    bool setData(const QModelIndex &index, const QVariant &value, int role = Qt::EditRole) override;

    bool hasWaveRow() const;
    int gaitIndexOf(int row) const;   // -1 for the wave row (or no such row)
    int rowOfGait(int gaitIndex) const; // -1: the wave row, or none without one
    // The gait a row lists (the wave's for its row), nullptr for no row.
    const NamedGait *namedGaitAt(int row) const;
    // The CSV's columns (stable English names: "dx_m", "worst_fitness", ...)
    // and a row's values under them: doubles, integers or text, invalid for
    // an unknown value.
    static QStringList exportHeader();
    QVariantList exportRow(int row) const;

private:
    void reload();
    void waveChanged();
    void resultsChanged();
    const GaitResults *resultsAt(int row) const;
    QVariant value(int row, int column) const;  // the numeric or text value, invalid when unknown
    QVariant display(int row, int column) const;
    QVariant toolTip(int row, int column) const;
    QString spreadText(const Gait &gait, const GaitResults &results) const;

    StudioDocument *m_document;
    const GaitMeasurer *m_measurer;
    std::optional<NamedGait> m_wave;     // the built-in wave while the robot is valid
    std::vector<QByteArray> m_keys;      // gaitKey per row
};

} // namespace loco
