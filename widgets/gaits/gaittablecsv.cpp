// SPDX-License-Identifier: GPL-3.0-or-later
#include "gaittablecsv.h"

#include "gaittablemodel.h"

#include <QLocale>
#include <QStringList>

namespace loco {

namespace {

QString field(const QVariant &value)
{
    if (!value.isValid())
        return {};
    switch (value.typeId()) {
    case QMetaType::Double: return QString::number(value.toDouble(), 'g', QLocale::FloatingPointShortest);
    case QMetaType::LongLong:
    case QMetaType::Int: return QString::number(value.toLongLong());
    default: break;
    }
    QString text = value.toString();
    if (text.contains(QLatin1Char(',')) || text.contains(QLatin1Char('"')) || text.contains(QLatin1Char('\n'))
        || text.contains(QLatin1Char('\r'))) {
        text.replace(QLatin1Char('"'), QStringLiteral("\"\""));
        text = QLatin1Char('"') + text + QLatin1Char('"');
    }
    return text;
}

} // namespace

QString gaitTableCsv(const GaitTableModel &model, const std::vector<int> &rows)
{
    QString csv = GaitTableModel::exportHeader().join(QLatin1Char(',')) + QLatin1Char('\n');
    for (const int row : rows) {
        QStringList fields;
        for (const QVariant &value : model.exportRow(row))
            fields << field(value);
        csv += fields.join(QLatin1Char(',')) + QLatin1Char('\n');
    }
    return csv;
}

} // namespace loco
