#pragma once

#include <QAbstractTableModel>

namespace loco {

class StudioDocument;

// The document's gaits as a table: name, CPG kind, fitness and origin.
// Gaits made for another shape stay listed but greyed, with a warning icon
// and a tooltip saying so (FitsRole tells views and tests). For a valid
// robot the first row is the built-in travelling wave, what plays when no
// gait is chosen (GaitIndexRole -1); the others are the document's gaits in
// order. Names can be edited; a rename is an undo step.
class GaitTableModel final : public QAbstractTableModel
{
    Q_OBJECT
    Q_DISABLE_COPY_MOVE(GaitTableModel)

public:
    enum Column { NameColumn, KindColumn, FitnessColumn, OriginColumn, ColumnCount };
    static constexpr int FitsRole = Qt::UserRole + 1; // bool: made for the current organism
    static constexpr int GaitIndexRole = Qt::UserRole + 2; // int: index in the document's gaits, -1: the wave

    explicit GaitTableModel(StudioDocument *document, QObject *parent = nullptr);

    int rowCount(const QModelIndex &parent = {}) const override;
    int columnCount(const QModelIndex &parent = {}) const override;
    QVariant data(const QModelIndex &index, int role = Qt::DisplayRole) const override;
    QVariant headerData(int section, Qt::Orientation orientation, int role = Qt::DisplayRole) const override;
    Qt::ItemFlags flags(const QModelIndex &index) const override;
    bool setData(const QModelIndex &index, const QVariant &value, int role = Qt::EditRole) override;

    bool hasWaveRow() const;
    int gaitIndexOf(int row) const;   // -1 for the wave row (or no such row)
    int rowOfGait(int gaitIndex) const; // -1: the wave row, or none without one

private:
    void reload();
    QVariant waveData(const QModelIndex &index, int role) const;

    StudioDocument *m_document;
};

} // namespace loco
