// SPDX-License-Identifier: GPL-3.0-or-later
#include "lipotrialoptimizer.h"

#include <dlib/global_optimization.h>

#include <ctime>
#include <optional>

namespace loco {

namespace {

dlib::matrix<double, 0, 1> toDlib(const Eigen::VectorXd &v)
{
    dlib::matrix<double, 0, 1> m(v.size());
    for (Eigen::Index i = 0; i < v.size(); ++i)
        m(i) = v[i];
    return m;
}

Eigen::VectorXd fromDlib(const dlib::matrix<double, 0, 1> &m)
{
    Eigen::VectorXd v(m.size());
    for (long i = 0; i < m.size(); ++i)
        v[i] = m(i);
    return v;
}

Bounds trustBox(const Bounds &bounds, const Eigen::VectorXd &start, double step)
{
    const Eigen::VectorXd radius = 2.0 * step * bounds.range();
    Bounds box{(start - radius).cwiseMax(bounds.lower), (start + radius).cwiseMin(bounds.upper)};
    // dlib needs every upper bound above its lower one.
    for (int i = 0; i < box.dimension(); ++i)
        if (!(box.upper[i] > box.lower[i]))
            box.upper[i] = box.lower[i] + 1e-12;
    return box;
}

} // namespace

struct LipoTrialOptimizer::Search
{
    std::unique_ptr<dlib::global_function_search> search;
    std::optional<dlib::function_evaluation_request> pending;
};

LipoTrialOptimizer::LipoTrialOptimizer(const Bounds &bounds, const Eigen::VectorXd &start, double startFitness,
                                       const TrialSearchSettings &settings)
    : m_box(trustBox(bounds, bounds.clamp(start), settings.step)), m_budget(settings.candidates),
      m_search(std::make_unique<Search>())
{
    const Eigen::VectorXd inside = m_box.clamp(bounds.clamp(start));
    std::vector<dlib::function_evaluation> initial{dlib::function_evaluation(toDlib(inside), startFitness)};
    m_search->search = std::make_unique<dlib::global_function_search>(
        std::vector<dlib::function_spec>{dlib::function_spec(toDlib(m_box.lower), toDlib(m_box.upper))},
        std::vector<std::vector<dlib::function_evaluation>>{initial});
    // dlib seeds with a time_t; the low 63 bits of ours keep it the same
    // on every platform where time_t is 64-bit (Debian's).
    m_search->search->set_seed(static_cast<time_t>(settings.seed & 0x7fffffffffffffffULL));
}

LipoTrialOptimizer::~LipoTrialOptimizer() = default;

std::optional<Eigen::VectorXd> LipoTrialOptimizer::next()
{
    if (m_search->pending)
        return fromDlib(m_search->pending->x());
    if (m_answered >= m_budget)
        return std::nullopt;
    m_search->pending.emplace(m_search->search->get_next_x());
    return fromDlib(m_search->pending->x());
}

void LipoTrialOptimizer::answer(double fitness)
{
    if (!m_search->pending)
        return;
    m_search->pending->set(fitness);
    m_search->pending.reset();
    ++m_answered;
}

} // namespace loco
