// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <QSortFilterProxyModel>

namespace loco {

// Sorts the gait table by GaitTableModel::SortRole: numbers as numbers
// (9.2 before 10.5, −0.5 before −0.1), text in the user's locale, and
// values not known yet after the known ones in either order.
class GaitSortProxy final : public QSortFilterProxyModel
{
    Q_OBJECT
    Q_DISABLE_COPY_MOVE(GaitSortProxy)

public:
    explicit GaitSortProxy(QObject *parent = nullptr);

protected:
    bool lessThan(const QModelIndex &left, const QModelIndex &right) const override;
};

} // namespace loco
