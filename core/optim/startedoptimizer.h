// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "bounds.h"
#include "optimizer.h"

#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace loco {

// A search that starts from the best of a few hand-made gaits
// (structuredStarts): its first iteration asks for those gaits (true
// evaluations like any other), then builds the inner optimizer around the
// best of them, told what that start scored, and the inner one runs from
// there. The best so far includes the starts, so a run never ends worse
// than its best start.
class StartedOptimizer final : public Optimizer
{
public:
    // Makes the inner optimizer around a start point, told the fitness that
    // point scored (always the same way for the same point and fitness:
    // restoring a checkpoint calls it again).
    using Factory = std::function<std::unique_ptr<Optimizer>(const Eigen::VectorXd &start, double startFitness)>;

    // Needs starts, each of the box's size (its contract, contract.h).
    StartedOptimizer(Bounds bounds, std::vector<Eigen::VectorXd> starts, Factory makeInner);

    std::string_view method() const override { return m_method; }
    std::vector<Eigen::VectorXd> ask() override;
    void tell(std::span<const double> fitness) override;
    OptimizerStats stats() const override;
    std::string settingsText() const override;
    QJsonObject saveState() const override;
    Result<void> restoreState(const QJsonObject &state) override;

    bool started() const { return m_inner != nullptr; }

private:
    void startFrom(std::vector<double> startFitness);

    Bounds m_bounds;
    std::vector<Eigen::VectorXd> m_starts;
    Factory m_makeInner;
    std::string m_method;          // the inner optimizer's
    std::string m_innerSettings;   // the inner optimizer's settings text
    std::vector<double> m_startFitness; // once told
    std::size_t m_chosen = 0;      // the best start
    std::unique_ptr<Optimizer> m_inner;
};

} // namespace loco
