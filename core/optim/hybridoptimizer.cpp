// SPDX-License-Identifier: GPL-3.0-or-later
#include "hybridoptimizer.h"

#include "contract.h"
#include "jsonvector.h"

#include <QJsonArray>

#include <algorithm>
#include <numeric>

namespace loco {

HybridOptimizer::HybridOptimizer(Bounds bounds, HybridSettings settings, std::uint64_t seed)
    : m_bounds(std::move(bounds)), m_settings(std::move(settings)), m_seed(seed)
{
    m_settings.pso.fitnessEstimation = false;
    m_settings.ga.fitnessEstimation = false;
    m_swarm = makeSwarm(0);
    m_psoBest.bestFitness = -std::numeric_limits<double>::infinity();
}

std::unique_ptr<ParticleSwarm> HybridOptimizer::makeSwarm(int run) const
{
    // Independent runs: each its own stream, derived from the seed.
    return std::make_unique<ParticleSwarm>(m_bounds, m_settings.pso, m_seed * 1000003ull + std::uint64_t(run) + 1);
}

std::vector<Eigen::VectorXd> HybridOptimizer::ask()
{
    if (m_ga)
        return m_ga->ask();
    m_pending = m_swarm->ask();
    return m_pending;
}

void HybridOptimizer::archive(const std::vector<Eigen::VectorXd> &points, std::span<const double> fitness)
{
    for (std::size_t i = 0; i < points.size(); ++i) {
        m_archive.push_back(points[i]);
        m_archiveFitness.push_back(fitness[i]);
    }
    // Keep the best distinct points, as many as the GA's population.
    std::vector<std::size_t> order(m_archive.size());
    std::iota(order.begin(), order.end(), 0);
    std::stable_sort(order.begin(), order.end(),
                     [&](std::size_t a, std::size_t b) { return m_archiveFitness[a] > m_archiveFitness[b]; });
    std::vector<Eigen::VectorXd> points2;
    std::vector<double> fitness2;
    for (std::size_t i : order) {
        if (static_cast<int>(points2.size()) >= m_settings.ga.population)
            break;
        if (!points2.empty() && points2.back() == m_archive[i])
            continue;
        points2.push_back(m_archive[i]);
        fitness2.push_back(m_archiveFitness[i]);
    }
    m_archive = std::move(points2);
    m_archiveFitness = std::move(fitness2);
}

void HybridOptimizer::startGa()
{
    m_ga = std::make_unique<GeneticAlgorithm>(m_bounds, m_settings.ga, m_seed);
    m_ga->seedPopulation(m_archive, m_archiveFitness);
    m_swarm.reset();
}

void HybridOptimizer::tell(std::span<const double> fitness)
{
    if (m_ga) {
        m_ga->tell(fitness);
        ++m_iteration;
        return;
    }
    if (fitness.size() != m_pending.size())
        contractViolation("hybrid: tell() needs one fitness per asked candidate");
    m_swarm->tell(fitness);
    archive(m_pending, fitness);
    ++m_iteration;
    const OptimizerStats s = m_swarm->stats();
    if (s.bestFitness > m_psoBest.bestFitness) {
        m_psoBest.bestFitness = s.bestFitness;
        m_psoBest.best = s.best;
    }
    m_psoBest.meanFitness = s.meanFitness;
    m_psoBest.stdFitness = s.stdFitness;
    if (s.iteration >= m_settings.psoIterations) {
        if (++m_run < m_settings.psoRuns)
            m_swarm = makeSwarm(m_run);
        else
            startGa();
    }
}

OptimizerStats HybridOptimizer::stats() const
{
    OptimizerStats s = m_psoBest;
    if (m_ga) {
        const OptimizerStats ga = m_ga->stats();
        s.meanFitness = ga.meanFitness;
        s.stdFitness = ga.stdFitness;
        if (ga.bestFitness > s.bestFitness) {
            s.bestFitness = ga.bestFitness;
            s.best = ga.best;
        }
    }
    s.iteration = m_iteration;
    s.estimatedEvaluations = 0;
    return s;
}

std::string HybridOptimizer::settingsText() const
{
    return "hybrid pso_runs=" + std::to_string(m_settings.psoRuns) + " pso_iterations="
           + std::to_string(m_settings.psoIterations) + " [" + ParticleSwarm(m_bounds, m_settings.pso, 0).settingsText()
           + "] then [" + GeneticAlgorithm(m_bounds, m_settings.ga, 0).settingsText() + "]";
}

QJsonObject HybridOptimizer::saveState() const
{
    QJsonArray archive;
    for (const Eigen::VectorXd &x : m_archive)
        archive.append(toJson(x));
    QJsonArray archiveFitness;
    for (double f : m_archiveFitness)
        archiveFitness.append(f);
    QJsonArray pending;
    for (const Eigen::VectorXd &x : m_pending)
        pending.append(toJson(x));
    QJsonObject state{
        {QStringLiteral("method"), QStringLiteral("hybrid")},
        {QStringLiteral("dimension"), m_bounds.dimension()},
        {QStringLiteral("run"), m_run},
        {QStringLiteral("iteration"), m_iteration},
        {QStringLiteral("archive"), archive},
        {QStringLiteral("archive_fitness"), archiveFitness},
        {QStringLiteral("pending"), pending},
        {QStringLiteral("pso_best_fitness"), m_psoBest.bestFitness},
        {QStringLiteral("pso_best"), toJson(m_psoBest.best)},
        {QStringLiteral("pso_mean"), m_psoBest.meanFitness},
        {QStringLiteral("pso_std"), m_psoBest.stdFitness},
    };
    if (m_ga)
        state.insert(QStringLiteral("ga"), m_ga->saveState());
    else
        state.insert(QStringLiteral("pso"), m_swarm->saveState());
    return state;
}

Result<void> HybridOptimizer::restoreState(const QJsonObject &state)
{
    if (state.value(QStringLiteral("method")).toString() != QLatin1String("hybrid")
        || state.value(QStringLiteral("dimension")).toInt() != m_bounds.dimension())
        return plainError("hybrid: the state is for another method or dimension");
    const int n = m_bounds.dimension();
    std::vector<Eigen::VectorXd> archive, pending;
    std::vector<double> archiveFitness;
    for (const QJsonValue &v : state.value(QStringLiteral("archive")).toArray()) {
        auto x = vectorFromJson(v, n);
        if (!x)
            return plainError("hybrid: bad archive");
        archive.push_back(*x);
    }
    for (const QJsonValue &v : state.value(QStringLiteral("archive_fitness")).toArray())
        archiveFitness.push_back(v.toDouble());
    for (const QJsonValue &v : state.value(QStringLiteral("pending")).toArray()) {
        auto x = vectorFromJson(v, n);
        if (!x)
            return plainError("hybrid: bad pending candidates");
        pending.push_back(*x);
    }
    const int run = state.value(QStringLiteral("run")).toInt(-1);
    if (archive.size() != archiveFitness.size() || run < 0 || run > m_settings.psoRuns)
        return plainError("hybrid: inconsistent state");
    std::unique_ptr<ParticleSwarm> swarm;
    std::unique_ptr<GeneticAlgorithm> ga;
    if (state.contains(QStringLiteral("ga"))) {
        ga = std::make_unique<GeneticAlgorithm>(m_bounds, m_settings.ga, m_seed);
        if (auto restored = ga->restoreState(state.value(QStringLiteral("ga")).toObject()); !restored)
            return restored;
    } else {
        swarm = makeSwarm(run);
        if (auto restored = swarm->restoreState(state.value(QStringLiteral("pso")).toObject()); !restored)
            return restored;
    }
    OptimizerStats psoBest;
    psoBest.bestFitness = state.value(QStringLiteral("pso_best_fitness")).toDouble();
    const QJsonArray bestArray = state.value(QStringLiteral("pso_best")).toArray();
    psoBest.best = bestArray.isEmpty() ? Eigen::VectorXd() : vectorFromJson(bestArray, n).value_or(Eigen::VectorXd());
    psoBest.meanFitness = state.value(QStringLiteral("pso_mean")).toDouble();
    psoBest.stdFitness = state.value(QStringLiteral("pso_std")).toDouble();

    m_run = run;
    m_iteration = state.value(QStringLiteral("iteration")).toInt();
    m_swarm = std::move(swarm);
    m_ga = std::move(ga);
    m_archive = std::move(archive);
    m_archiveFitness = std::move(archiveFitness);
    m_pending = std::move(pending);
    m_psoBest = psoBest;
    return success();
}

} // namespace loco
