// SPDX-License-Identifier: GPL-3.0-or-later
#include "gaitsortproxy.h"

#include "gaittablemodel.h"

namespace loco {

GaitSortProxy::GaitSortProxy(QObject *parent) : QSortFilterProxyModel(parent)
{
    setSortRole(GaitTableModel::SortRole);
    setDynamicSortFilter(true); // values arriving from the background re-sort
}

bool GaitSortProxy::lessThan(const QModelIndex &left, const QModelIndex &right) const
{
    const QVariant l = left.data(sortRole());
    const QVariant r = right.data(sortRole());
    // Descending order asks lessThan(right, left): answer so that unknown
    // values end up last both ways. Ties answer false: the sort is stable,
    // so equal rows keep the document's order.
    if (!l.isValid() || !r.isValid()) {
        if (l.isValid() == r.isValid())
            return false;
        return l.isValid() == (sortOrder() == Qt::AscendingOrder);
    }
    if (l.typeId() == QMetaType::Double && r.typeId() == QMetaType::Double)
        return l.toDouble() < r.toDouble();
    return l.toString().localeAwareCompare(r.toString()) < 0;
}

} // namespace loco
