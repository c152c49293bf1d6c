// SPDX-License-Identifier: GPL-3.0-or-later
#include "particleswarm.h"

#include "contract.h"
#include "jsonvector.h"

#include <QJsonArray>
#include <QJsonValue>

#include <array>
#include <charconv>
#include <cmath>
#include <limits>
#include <optional>

namespace loco {

namespace {

// Shortest text that reads back to the same double.
std::string number(double value)
{
    std::array<char, 32> buffer{};
    const auto result = std::to_chars(buffer.data(), buffer.data() + buffer.size(), value);
    return std::string(buffer.data(), result.ptr);
}

QJsonArray toJson(const std::vector<Eigen::VectorXd> &vectors)
{
    QJsonArray a;
    for (const Eigen::VectorXd &v : vectors)
        a.append(loco::toJson(v));
    return a;
}

QJsonArray toJson(const std::vector<RatedFitness> &rated)
{
    QJsonArray a;
    for (const RatedFitness &r : rated)
        a.append(QJsonArray{r.fitness, r.reliability});
    return a;
}

QJsonArray toJson(const std::vector<int> &indices)
{
    QJsonArray a;
    for (int i : indices)
        a.append(i);
    return a;
}

std::optional<std::vector<Eigen::VectorXd>> vectorsFromJson(const QJsonValue &value, int count, int size)
{
    const QJsonArray a = value.toArray();
    if (!value.isArray() || a.size() != count)
        return std::nullopt;
    std::vector<Eigen::VectorXd> result;
    for (int i = 0; i < count; ++i) {
        auto v = vectorFromJson(a.at(i), size);
        if (!v)
            return std::nullopt;
        result.push_back(std::move(*v));
    }
    return result;
}

std::optional<std::vector<RatedFitness>> ratedFromJson(const QJsonValue &value, int count)
{
    const QJsonArray a = value.toArray();
    if (!value.isArray() || a.size() != count)
        return std::nullopt;
    std::vector<RatedFitness> result;
    for (int i = 0; i < count; ++i) {
        const QJsonArray pair = a.at(i).toArray();
        if (pair.size() != 2 || !pair.at(0).isDouble() || !pair.at(1).isDouble())
            return std::nullopt;
        result.push_back({pair.at(0).toDouble(), pair.at(1).toDouble()});
    }
    return result;
}

// Indices in 0..count-1, strictly increasing (both the pending batch and a
// neighbourhood are kept in particle order).
std::optional<std::vector<int>> indicesFromJson(const QJsonValue &value, int count, int exclude = -1)
{
    if (!value.isArray())
        return std::nullopt;
    std::vector<int> result;
    for (const QJsonValue &item : value.toArray()) {
        if (!item.isDouble())
            return std::nullopt;
        const double d = item.toDouble();
        const int i = int(d);
        if (double(i) != d || i < 0 || i >= count || i == exclude || (!result.empty() && i <= result.back()))
            return std::nullopt;
        result.push_back(i);
    }
    return result;
}

std::optional<long long> integerFromJson(const QJsonValue &value)
{
    if (!value.isDouble())
        return std::nullopt;
    const double d = value.toDouble();
    // Exact integers only; 2^53 bounds what a JSON double holds exactly.
    if (!(std::abs(d) <= 9007199254740992.0) || std::floor(d) != d)
        return std::nullopt;
    return static_cast<long long>(d);
}

} // namespace

ParticleSwarm::ParticleSwarm(Bounds bounds, PsoSettings settings, std::uint64_t seed)
    : m_bounds(std::move(bounds)), m_settings(settings), m_random(seed)
{
    const int n = m_bounds.dimension();
    if (n < 1 || m_bounds.upper.size() != n)
        contractViolation("ParticleSwarm: bounds must have equal, nonzero dimension");
    if (!m_bounds.lower.allFinite() || !m_bounds.upper.allFinite()
        || (m_bounds.lower.array() > m_bounds.upper.array()).any())
        contractViolation("ParticleSwarm: bounds must be finite with lower <= upper");
    const PsoSettings &s = m_settings;
    if (s.particles < 1 || s.tkeep < 1)
        contractViolation("ParticleSwarm: particles and tkeep must be at least 1");
    if (!std::isfinite(s.c1) || !std::isfinite(s.c2) || !std::isfinite(s.inertia) || !std::isfinite(s.vmax)
        || s.vmax < 0 || !(s.pc >= 0 && s.pc <= 1) || !std::isfinite(s.rMin)
        || !(s.trueEvaluationFloor >= 0 && s.trueEvaluationFloor <= 1))
        contractViolation("ParticleSwarm: settings out of range");

    m_vmax = s.vmax * m_bounds.range();
    const std::size_t p = std::size_t(s.particles);
    m_x.resize(p);
    m_v.resize(p);
    for (std::size_t i = 0; i < p; ++i) {
        m_x[i].resize(n);
        m_v[i].resize(n);
        for (int d = 0; d < n; ++d)
            m_x[i][d] = m_random.uniform(m_bounds.lower[d], m_bounds.upper[d]);
        for (int d = 0; d < n; ++d)
            m_v[i][d] = m_random.uniform(-m_vmax[d], m_vmax[d]);
    }
    m_xFitness.assign(p, RatedFitness{});
    m_previous = m_x;
    m_previousFitness.assign(p, RatedFitness{});
    m_pbest = m_x;
    m_pbestFitness.assign(p, RatedFitness{});
    m_gbest = m_x;
    m_gbestFitness.assign(p, RatedFitness{});
    generateNeighbourhoods();
    // The initial swarm is always evaluated truly.
    for (int i = 0; i < s.particles; ++i)
        m_pending.push_back(i);
}

std::string_view ParticleSwarm::method() const
{
    return m_settings.fitnessEstimation ? "fe-pso" : "pso";
}

std::vector<Eigen::VectorXd> ParticleSwarm::ask()
{
    std::vector<Eigen::VectorXd> batch;
    batch.reserve(m_pending.size());
    for (int i : m_pending)
        batch.push_back(m_x[std::size_t(i)]);
    return batch;
}

void ParticleSwarm::tell(std::span<const double> fitness)
{
    if (fitness.size() != m_pending.size())
        contractViolation("ParticleSwarm::tell: expected " + std::to_string(m_pending.size())
                          + " fitness values, got " + std::to_string(fitness.size()));
    for (double f : fitness)
        if (!std::isfinite(f))
            contractViolation("ParticleSwarm::tell: fitness must be finite");

    for (std::size_t k = 0; k < fitness.size(); ++k) {
        const std::size_t i = std::size_t(m_pending[k]);
        m_xFitness[i] = {fitness[k], 1.0};
        if (!m_hasBest || fitness[k] > m_bestFitness) {
            m_hasBest = true;
            m_bestFitness = fitness[k];
            m_best = m_x[i];
        }
    }
    m_pending.clear();
    // Estimates count once their iteration completes, so that after N tells
    // simulated + estimated = N · particles.
    m_estimated += m_estimatedPending;
    m_estimatedPending = 0;
    // Alg. 2 sets pbest := x at initialization, so G(pbest) = G(x^0).
    if (m_iteration == 0)
        m_pbestFitness = m_xFitness;

    double sum = 0;
    for (const RatedFitness &r : m_xFitness)
        sum += r.fitness;
    m_meanFitness = sum / double(m_xFitness.size());
    double squares = 0;
    for (const RatedFitness &r : m_xFitness)
        squares += (r.fitness - m_meanFitness) * (r.fitness - m_meanFitness);
    m_stdFitness = std::sqrt(squares / double(m_xFitness.size()));

    runPass();
    ++m_iteration;
}

void ParticleSwarm::generateNeighbourhoods()
{
    const int p = m_settings.particles;
    m_neighbours.assign(std::size_t(p), {});
    for (int i = 0; i < p; ++i)
        for (int j = 0; j < p; ++j)
            if (j != i && m_random.chance(m_settings.pc))
                m_neighbours[std::size_t(i)].push_back(j);
}

void ParticleSwarm::runPass()
{
    // Alg. 3: the structure built at construction serves iterations
    // 0..t_keep-1, then it is rebuilt entirely every t_keep iterations.
    if (m_iteration > 0 && m_iteration % m_settings.tkeep == 0)
        generateNeighbourhoods();

    // x^{k-1} is FE-PSO's fourth parent of x^{k+1}; the loop overwrites it.
    const bool fe = m_settings.fitnessEstimation;
    const std::vector<Eigen::VectorXd> older = fe ? m_previous : std::vector<Eigen::VectorXd>{};
    const std::vector<RatedFitness> olderFitness = fe ? m_previousFitness : std::vector<RatedFitness>{};
    const bool hadOlder = m_hasPrevious;

    const int n = m_bounds.dimension();
    for (std::size_t i = 0; i < m_x.size(); ++i) {
        if (m_xFitness[i].fitness > m_pbestFitness[i].fitness) {
            m_pbest[i] = m_x[i];
            m_pbestFitness[i] = m_xFitness[i];
        }
        // Ties keep i's own pbest, then the earlier neighbour.
        std::size_t g = i;
        for (int j : m_neighbours[i])
            if (m_pbestFitness[std::size_t(j)].fitness > m_pbestFitness[g].fitness)
                g = std::size_t(j);
        m_gbest[i] = m_pbest[g];
        m_gbestFitness[i] = m_pbestFitness[g];

        m_previous[i] = m_x[i];
        m_previousFitness[i] = m_xFitness[i];
        Eigen::VectorXd &x = m_x[i];
        Eigen::VectorXd &v = m_v[i];
        x += v;
        for (int d = 0; d < n; ++d) {
            if (x[d] < m_bounds.lower[d]) {
                x[d] = m_bounds.lower[d];
                v[d] = 0;
            } else if (x[d] > m_bounds.upper[d]) {
                x[d] = m_bounds.upper[d];
                v[d] = 0;
            }
        }
        const double r1 = m_random.uniform();
        const double r2 = m_random.uniform();
        v = m_settings.inertia * v + m_settings.c1 * r1 * (m_pbest[i] - x) + m_settings.c2 * r2 * (m_gbest[i] - x);
        v = v.cwiseMax(-m_vmax).cwiseMin(m_vmax);
    }
    m_hasPrevious = true;

    m_pending.clear();
    for (std::size_t i = 0; i < m_x.size(); ++i) {
        if (!m_settings.fitnessEstimation) {
            m_pending.push_back(int(i));
            continue;
        }
        std::vector<EstimationParent> parents;
        parents.push_back({&m_previous[i], m_previousFitness[i]});
        if (hadOlder)
            parents.push_back({&older[i], olderFitness[i]});
        parents.push_back({&m_pbest[i], m_pbestFitness[i]});
        parents.push_back({&m_gbest[i], m_gbestFitness[i]});
        const RatedFitness estimate = estimateFitness(m_x[i], parents, m_bounds);
        // Until told, a pending particle holds its estimate (never compared).
        m_xFitness[i] = estimate;
        if (needsTrueEvaluation(estimate, m_settings.rMin, m_settings.trueEvaluationFloor, m_random))
            m_pending.push_back(int(i));
        else
            ++m_estimatedPending;
    }
}

OptimizerStats ParticleSwarm::stats() const
{
    OptimizerStats s;
    s.iteration = m_iteration;
    s.bestFitness = m_hasBest ? m_bestFitness : -std::numeric_limits<double>::infinity();
    s.best = m_best;
    s.meanFitness = m_meanFitness;
    s.stdFitness = m_stdFitness;
    s.estimatedEvaluations = m_estimated;
    return s;
}

std::string ParticleSwarm::settingsText() const
{
    const PsoSettings &s = m_settings;
    std::string text = "particles=" + std::to_string(s.particles) + " c1=" + number(s.c1) + " c2=" + number(s.c2)
                       + " inertia=" + number(s.inertia) + " vmax=" + number(s.vmax) + " pc=" + number(s.pc)
                       + " tkeep=" + std::to_string(s.tkeep)
                       + " fitnessEstimation=" + (s.fitnessEstimation ? "true" : "false")
                       + " rMin=" + number(s.rMin) + " trueEvaluationFloor=" + number(s.trueEvaluationFloor);
    return text;
}

QJsonObject ParticleSwarm::saveState() const
{
    QJsonObject state;
    state["method"] = QString::fromLatin1(method().data(), qsizetype(method().size()));
    state["dimension"] = m_bounds.dimension();
    state["particles"] = m_settings.particles;
    state["settings"] = QString::fromStdString(settingsText());
    state["iteration"] = m_iteration;
    state["estimatedEvaluations"] = double(m_estimated);
    state["estimatedPending"] = m_estimatedPending;
    state["x"] = toJson(m_x);
    state["v"] = toJson(m_v);
    state["xFitness"] = toJson(m_xFitness);
    state["hasPrevious"] = m_hasPrevious;
    state["previous"] = toJson(m_previous);
    state["previousFitness"] = toJson(m_previousFitness);
    state["pbest"] = toJson(m_pbest);
    state["pbestFitness"] = toJson(m_pbestFitness);
    state["gbest"] = toJson(m_gbest);
    state["gbestFitness"] = toJson(m_gbestFitness);
    QJsonArray neighbours;
    for (const std::vector<int> &n : m_neighbours)
        neighbours.append(toJson(n));
    state["neighbourhoods"] = neighbours;
    state["pending"] = toJson(m_pending);
    state["hasBest"] = m_hasBest;
    if (m_hasBest) {
        state["bestFitness"] = m_bestFitness;
        state["best"] = loco::toJson(m_best);
    }
    state["meanFitness"] = m_meanFitness;
    state["stdFitness"] = m_stdFitness;
    state["random"] = QString::fromStdString(m_random.state());
    return state;
}

Result<void> ParticleSwarm::restoreState(const QJsonObject &state)
{
    const int n = m_bounds.dimension();
    const int p = m_settings.particles;
    if (state.value("method").toString().toStdString() != method())
        return plainError("checkpoint is for method '" + state.value("method").toString().toStdString() + "', not '"
                          + std::string(method()) + "'");
    if (integerFromJson(state.value("dimension")) != n)
        return plainError("checkpoint dimension does not match (" + std::to_string(n) + " expected)");
    if (integerFromJson(state.value("particles")) != p)
        return plainError("checkpoint particle count does not match (" + std::to_string(p) + " expected)");

    // Everything is parsed into a copy first, so a bad checkpoint leaves
    // this optimizer unchanged. Each step names the field it failed on.
    ParticleSwarm next = *this;
    for (const auto step : {&ParticleSwarm::restoreCounters, &ParticleSwarm::restoreSwarm,
                            &ParticleSwarm::restoreNeighbourhoods, &ParticleSwarm::restoreStatistics}) {
        if (const char *field = (next.*step)(state))
            return plainError(std::string("checkpoint field '") + field + "' is missing or malformed");
    }
    *this = std::move(next);
    return success();
}

const char *ParticleSwarm::restoreCounters(const QJsonObject &state)
{
    const int p = m_settings.particles;
    const auto iteration = integerFromJson(state.value("iteration"));
    if (!iteration || *iteration < 0 || *iteration > std::numeric_limits<int>::max())
        return "iteration";
    m_iteration = int(*iteration);
    const auto estimated = integerFromJson(state.value("estimatedEvaluations"));
    if (!estimated || *estimated < 0)
        return "estimatedEvaluations";
    m_estimated = *estimated;
    const auto estimatedPending = integerFromJson(state.value("estimatedPending"));
    if (!estimatedPending || *estimatedPending < 0 || *estimatedPending > p)
        return "estimatedPending";
    m_estimatedPending = int(*estimatedPending);
    return nullptr;
}

// Positions, velocities and the personal and neighbourhood bests.
const char *ParticleSwarm::restoreSwarm(const QJsonObject &state)
{
    const int n = m_bounds.dimension();
    const int p = m_settings.particles;
    const auto readVectors = [&](const char *key, std::vector<Eigen::VectorXd> &into) {
        auto v = vectorsFromJson(state.value(key), p, n);
        if (!v)
            return false;
        into = std::move(*v);
        return true;
    };
    const auto readRated = [&](const char *key, std::vector<RatedFitness> &into) {
        auto r = ratedFromJson(state.value(key), p);
        if (!r)
            return false;
        into = std::move(*r);
        return true;
    };
    if (!readVectors("x", m_x))
        return "x";
    if (!readVectors("v", m_v))
        return "v";
    if (!readRated("xFitness", m_xFitness))
        return "xFitness";
    if (!state.value("hasPrevious").isBool())
        return "hasPrevious";
    m_hasPrevious = state.value("hasPrevious").toBool();
    if (!readVectors("previous", m_previous))
        return "previous";
    if (!readRated("previousFitness", m_previousFitness))
        return "previousFitness";
    if (!readVectors("pbest", m_pbest))
        return "pbest";
    if (!readRated("pbestFitness", m_pbestFitness))
        return "pbestFitness";
    if (!readVectors("gbest", m_gbest))
        return "gbest";
    if (!readRated("gbestFitness", m_gbestFitness))
        return "gbestFitness";
    return nullptr;
}

const char *ParticleSwarm::restoreNeighbourhoods(const QJsonObject &state)
{
    const int p = m_settings.particles;
    const QJsonArray neighbours = state.value("neighbourhoods").toArray();
    if (!state.value("neighbourhoods").isArray() || neighbours.size() != p)
        return "neighbourhoods";
    for (int i = 0; i < p; ++i) {
        auto list = indicesFromJson(neighbours.at(i), p, i);
        if (!list)
            return "neighbourhoods";
        m_neighbours[std::size_t(i)] = std::move(*list);
    }
    auto pending = indicesFromJson(state.value("pending"), p);
    if (!pending)
        return "pending";
    m_pending = std::move(*pending);
    return nullptr;
}

// The best so far, the generation's statistics and the generator.
const char *ParticleSwarm::restoreStatistics(const QJsonObject &state)
{
    if (!state.value("hasBest").isBool())
        return "hasBest";
    m_hasBest = state.value("hasBest").toBool();
    if (m_hasBest) {
        if (!state.value("bestFitness").isDouble())
            return "bestFitness";
        m_bestFitness = state.value("bestFitness").toDouble();
        auto best = vectorFromJson(state.value("best"), m_bounds.dimension());
        if (!best)
            return "best";
        m_best = std::move(*best);
    } else {
        m_bestFitness = 0;
        m_best = Eigen::VectorXd();
    }
    if (!state.value("meanFitness").isDouble())
        return "meanFitness";
    m_meanFitness = state.value("meanFitness").toDouble();
    if (!state.value("stdFitness").isDouble())
        return "stdFitness";
    m_stdFitness = state.value("stdFitness").toDouble();
    if (!state.value("random").isString() || !m_random.setState(state.value("random").toString().toStdString()))
        return "random";
    return nullptr;
}

} // namespace loco
