// SPDX-License-Identifier: GPL-3.0-or-later
#include "bobyqatrialoptimizer.h"

#include <nlopt.hpp>

#include <vector>

namespace loco {

namespace {

std::vector<double> toStd(const Eigen::VectorXd &v)
{
    return std::vector<double>(v.data(), v.data() + v.size());
}

} // namespace

BobyqaTrialOptimizer::BobyqaTrialOptimizer(const Bounds &bounds, const Eigen::VectorXd &start, double startFitness,
                                           const TrialSearchSettings &settings)
    : m_bounds(bounds), m_start(bounds.clamp(start)), m_startFitness(startFitness), m_settings(settings)
{
}

BobyqaTrialOptimizer::~BobyqaTrialOptimizer()
{
    m_bridge.cancel();
    if (m_worker.joinable())
        m_worker.join();
}

void BobyqaTrialOptimizer::run()
{
    const int n = m_bounds.dimension();
    nlopt::opt opt(nlopt::LN_BOBYQA, static_cast<unsigned>(n));
    opt.set_lower_bounds(toStd(m_bounds.lower));
    opt.set_upper_bounds(toStd(m_bounds.upper));
    Eigen::VectorXd step = m_settings.step * m_bounds.range();
    for (int i = 0; i < n; ++i)
        if (!(step[i] > 0))
            step[i] = 1e-9; // a zero-width parameter: NLopt needs a positive step
    opt.set_initial_step(toStd(step));
    // NLopt counts the start's evaluation, which costs no trial here.
    opt.set_maxeval(m_settings.candidates + 1);
    // Relative changes below this are trial noise, not a better gait.
    opt.set_xtol_rel(1e-4);
    auto objective = [](const std::vector<double> &x, std::vector<double> &, void *data) -> double {
        auto *self = static_cast<BobyqaTrialOptimizer *>(data);
        const Eigen::VectorXd point = Eigen::Map<const Eigen::VectorXd>(x.data(), static_cast<Eigen::Index>(x.size()));
        // NLopt rescales by the step and back, so its first point is the
        // start up to roundoff: answered from the start's trial, not rerun.
        if (((point - self->m_start).cwiseAbs().array() <= 1e-9 * self->m_bounds.range().array()).all())
            return self->m_startFitness;
        const std::optional<double> fitness = self->m_bridge.evaluate(point);
        if (!fitness)
            throw nlopt::forced_stop();
        return *fitness;
    };
    opt.set_max_objective(objective, this);
    std::vector<double> x = toStd(m_start);
    double best = 0;
    try {
        opt.optimize(x, best);
    } catch (const std::exception &) {
        // forced_stop (cancelled), or NLopt's roundoff-limited end: either way
        // the trials already answered are all there is.
    }
    m_bridge.finish();
}

std::optional<Eigen::VectorXd> BobyqaTrialOptimizer::next()
{
    if (m_pending)
        return m_pending;
    if (m_done || m_answered >= m_settings.candidates)
        return std::nullopt;
    if (!m_worker.joinable())
        m_worker = std::thread([this] { run(); });
    m_pending = m_bridge.takeRequest();
    if (!m_pending)
        m_done = true;
    return m_pending;
}

void BobyqaTrialOptimizer::answer(double fitness)
{
    if (!m_pending)
        return;
    m_pending.reset();
    ++m_answered;
    m_bridge.answer(fitness);
}

} // namespace loco
