// SPDX-License-Identifier: GPL-3.0-or-later
#include "jsonvector.h"

namespace loco {

QJsonArray toJson(const Eigen::VectorXd &v)
{
    QJsonArray a;
    for (Eigen::Index i = 0; i < v.size(); ++i)
        a.append(v[i]);
    return a;
}

std::optional<Eigen::VectorXd> vectorFromJson(const QJsonValue &value, int size)
{
    const QJsonArray a = value.toArray();
    if (!value.isArray() || a.size() != size)
        return std::nullopt;
    Eigen::VectorXd v(size);
    for (int i = 0; i < size; ++i) {
        if (!a.at(i).isDouble())
            return std::nullopt;
        v[i] = a.at(i).toDouble();
    }
    return v;
}

QJsonArray toJson(const Eigen::MatrixXd &m)
{
    QJsonArray rows;
    for (Eigen::Index r = 0; r < m.rows(); ++r)
        rows.append(toJson(Eigen::VectorXd(m.row(r).transpose())));
    return rows;
}

std::optional<Eigen::MatrixXd> matrixFromJson(const QJsonValue &value, int rows, int cols)
{
    const QJsonArray a = value.toArray();
    if (!value.isArray() || a.size() != rows)
        return std::nullopt;
    Eigen::MatrixXd m(rows, cols);
    for (int r = 0; r < rows; ++r) {
        const auto row = vectorFromJson(a.at(r), cols);
        if (!row)
            return std::nullopt;
        m.row(r) = row->transpose();
    }
    return m;
}

} // namespace loco
