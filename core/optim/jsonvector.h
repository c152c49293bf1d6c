// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <Eigen/Core>
#include <QJsonArray>

#include <optional>

namespace loco {

// Eigen vectors and matrices in checkpoints. Doubles survive exactly: Qt
// writes the shortest text that reads back to the same value.
QJsonArray toJson(const Eigen::VectorXd &v);
std::optional<Eigen::VectorXd> vectorFromJson(const QJsonValue &value, int size);
QJsonArray toJson(const Eigen::MatrixXd &m); // row-major array of rows
std::optional<Eigen::MatrixXd> matrixFromJson(const QJsonValue &value, int rows, int cols);

} // namespace loco
