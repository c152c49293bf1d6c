// SPDX-License-Identifier: GPL-3.0-or-later
#include "geneticalgorithm.h"

#include "contract.h"
#include "fitnessestimation.h"
#include "jsonvector.h"
#include "undx.h"

#include <QJsonArray>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <limits>
#include <optional>
#include <utility>

namespace loco {

// Design decisions (the thesis leaves them open):
// - Mating pool = the kept individuals: Alg. 1 selects before crossover, so
//   the forgotten ones do not mate. Measured on 10-D test functions, seeds
//   1–10: mating over all 150 reached only −1e-4…−6e-4 on sphere and −1.3…−34
//   on Rastrigin after 200 generations (pool of 60: −4e-6…−2e-4, −2e-5…−2e-3).
// - x1, x2 by roulette, x3 uniformly among the other members of the pool.
//   3.2.2 says all three come from the roulette, 3.2.2.1 (like UNDX's
//   authors, Ono & Kobayashi) that x3 is "randomly selected". x3 only sets
//   the spread D across d; a fitness-biased x3 measured about the same, so we
//   follow the specific section and keep the spread unbiased.
// - x2 is redrawn (up to kRedraws times) while it is x1 or sits on x1; then
//   any other member is taken, and a zero d is left to undx().
// - Children leaving the box are clamped to it (before mutation, which stays
//   in range anyway): the fitness is undefined outside, and clamping keeps
//   the child's direction per gene. Mutation touches only the children.
// - Estimation (FE-GA): parents are x1, x2 and the two members of the whole
//   previous generation (all of it, not just the pool: more near neighbours)
//   with the highest S·r, x1 and x2 excluded.
// - stats() mean/std: over the population's fitness (true and estimated),
//   std with 1/N.

namespace {

constexpr double kRouletteFloor = 0.1;
constexpr int kRedraws = 16;

// How many individuals the settings keep each generation, or why they cannot work.
Result<int> keepOf(const Bounds &b, const GaSettings &s)
{
    const Eigen::Index n = b.lower.size();
    if (n < 1 || b.upper.size() != n)
        return plainError("GA: bounds must have one lower and one upper value per dimension");
    if (!b.lower.allFinite() || !b.upper.allFinite() || !(b.lower.array() < b.upper.array()).all())
        return plainError("GA: every lower bound must be finite and below its upper bound");
    if (s.population < 3)
        return plainError("GA: population must be at least 3");
    if (!(s.keepFraction >= 0 && s.keepFraction < 1))
        return plainError("GA: keepFraction must be in [0, 1)");
    const int keep = int(std::lround(s.population * s.keepFraction));
    // UNDX needs three distinct parents from the kept pool, and at least one
    // child must be made.
    if (keep < 3 || keep >= s.population)
        return plainError("GA: population × keepFraction must keep at least 3 and replace at least 1");
    if (!(s.mutationRate >= 0 && s.mutationRate <= 1))
        return plainError("GA: mutationRate must be in [0, 1]");
    if (!(s.sigmaXi2 >= 0 && std::isfinite(s.sigmaXi2)) || !(s.sigmaEta2Factor >= 0 && std::isfinite(s.sigmaEta2Factor)))
        return plainError("GA: UNDX variances must be finite and non-negative");
    if (!(s.rMin >= 0 && s.rMin <= 1) || !(s.trueEvaluationFloor >= 0 && s.trueEvaluationFloor <= 1))
        return plainError("GA: rMin and trueEvaluationFloor must be in [0, 1]");
    return keep;
}

std::string number(double v)
{
    char buffer[32];
    const auto result = std::to_chars(buffer, buffer + sizeof buffer, v);
    return std::string(buffer, result.ptr);
}

// Best first; stable, so ties keep their order and runs stay reproducible.
void sortByFitness(std::vector<GeneticAlgorithm::Individual> &population)
{
    std::stable_sort(population.begin(), population.end(),
                     [](const auto &a, const auto &b) { return a.fitness > b.fitness; });
}

QJsonArray individualsToJson(const std::vector<GeneticAlgorithm::Individual> &individuals)
{
    QJsonArray a;
    for (const auto &i : individuals)
        a.append(QJsonObject{{"x", toJson(i.x)}, {"fitness", i.fitness}, {"reliability", i.reliability}});
    return a;
}

bool individualsFromJson(const QJsonValue &value, int count, int dimension,
                         std::vector<GeneticAlgorithm::Individual> &out)
{
    const QJsonArray a = value.toArray();
    if (!value.isArray() || a.size() != count)
        return false;
    out.clear();
    for (const QJsonValue &v : a) {
        const QJsonObject o = v.toObject();
        auto x = vectorFromJson(o.value("x"), dimension);
        const QJsonValue f = o.value("fitness"), r = o.value("reliability");
        if (!x || !x->allFinite() || !f.isDouble() || !r.isDouble() || !std::isfinite(f.toDouble())
            || !(r.toDouble() >= 0 && r.toDouble() <= 1))
            return false;
        out.push_back({std::move(*x), f.toDouble(), r.toDouble()});
    }
    return true;
}

bool readCount(const QJsonObject &o, const char *key, long long &out)
{
    const QJsonValue v = o.value(key);
    if (!v.isDouble())
        return false;
    const double d = v.toDouble();
    if (!(d >= 0 && d <= 9007199254740992.0) || d != std::floor(d))
        return false;
    out = static_cast<long long>(d);
    return true;
}

} // namespace

std::vector<double> rouletteWheel(std::span<const double> fitness)
{
    std::vector<double> wheel(fitness.size());
    if (fitness.empty())
        return wheel;
    const auto [lowest, highest] = std::minmax_element(fitness.begin(), fitness.end());
    // Scaled to [−1, 1] first so that huge finite values cannot overflow;
    // the scale cancels in w_i / Σw.
    const double scale = std::max(std::abs(*lowest), std::abs(*highest));
    const double lo = scale > 0 ? *lowest / scale : 0, hi = scale > 0 ? *highest / scale : 0;
    const double range = hi - lo;
    const double shift = std::min(lo, 0.0) - kRouletteFloor * range;
    double sum = 0;
    for (std::size_t i = 0; i < fitness.size(); ++i) {
        // All equal (range 0, e.g. all 0 or all negative): uniform.
        sum += range > 0 ? fitness[i] / scale - shift : 1.0;
        wheel[i] = sum;
    }
    return wheel;
}

int spinRoulette(std::span<const double> wheel, Random &random)
{
    const double r = random.uniform() * wheel.back();
    // First slot whose cumulative weight exceeds r, as Alg. 4's linear scan.
    const auto it = std::upper_bound(wheel.begin(), wheel.end(), r);
    return int(std::min<std::ptrdiff_t>(it - wheel.begin(), std::ptrdiff_t(wheel.size()) - 1));
}

void mutate(Eigen::VectorXd &x, const Bounds &bounds, double rate, Random &random)
{
    for (Eigen::Index j = 0; j < x.size(); ++j)
        if (random.chance(rate))
            x[j] = random.uniform(bounds.lower[j], bounds.upper[j]);
}

GeneticAlgorithm::GeneticAlgorithm(Bounds bounds, GaSettings settings, std::uint64_t seed)
    : m_bounds(std::move(bounds)), m_settings(settings), m_random(seed)
{
    const Result<int> keep = keepOf(m_bounds, m_settings);
    if (!keep)
        contractViolation(keep.error().message); // the request checks the settings a user gives
    m_keep = *keep;
}

std::string_view GeneticAlgorithm::method() const
{
    return m_settings.fitnessEstimation ? "fe-ga" : "ga";
}

std::vector<Eigen::VectorXd> GeneticAlgorithm::ask()
{
    if (!m_pending) {
        if (m_population.empty()) {
            m_children.assign(std::size_t(m_settings.population), {});
            for (Individual &c : m_children) {
                c.x.resize(m_bounds.dimension());
                for (int j = 0; j < m_bounds.dimension(); ++j)
                    c.x[j] = m_random.uniform(m_bounds.lower[j], m_bounds.upper[j]);
            }
            m_asked.resize(m_children.size());
            for (std::size_t i = 0; i < m_asked.size(); ++i)
                m_asked[i] = int(i);
        } else {
            makeChildren();
        }
        m_pending = true;
    }
    std::vector<Eigen::VectorXd> batch;
    batch.reserve(m_asked.size());
    for (int i : m_asked)
        batch.push_back(m_children[std::size_t(i)].x);
    return batch;
}

void GeneticAlgorithm::makeChildren()
{
    const int n = m_bounds.dimension();
    const double sigmaEta2 = m_settings.sigmaEta2Factor / n;
    const int newCount = m_settings.population - m_keep;

    std::vector<double> poolFitness(static_cast<std::size_t>(m_keep));
    for (int i = 0; i < m_keep; ++i)
        poolFitness[std::size_t(i)] = m_population[std::size_t(i)].fitness;
    const std::vector<double> wheel = rouletteWheel(poolFitness);

    m_children.assign(std::size_t(newCount), {});
    m_asked.clear();
    for (int c = 0; c < newCount; ++c) {
        const int i1 = spinRoulette(wheel, m_random);
        const Eigen::VectorXd &x1 = m_population[std::size_t(i1)].x;
        int i2 = i1;
        for (int t = 0; t < kRedraws && (i2 == i1 || m_population[std::size_t(i2)].x == x1); ++t)
            i2 = spinRoulette(wheel, m_random);
        if (i2 == i1) {
            i2 = m_random.index(m_keep - 1);
            i2 += i2 >= i1;
        }
        // Uniform over the pool without i1, i2.
        int i3 = m_random.index(m_keep - 2);
        for (int skip : {std::min(i1, i2), std::max(i1, i2)})
            i3 += i3 >= skip;

        Individual &child = m_children[std::size_t(c)];
        child.x = undx(x1, m_population[std::size_t(i2)].x, m_population[std::size_t(i3)].x,
                       m_settings.sigmaXi2, sigmaEta2, m_random);
        child.x = m_bounds.clamp(child.x);
        mutate(child.x, m_bounds, m_settings.mutationRate, m_random);

        if (!m_settings.fitnessEstimation) {
            m_asked.push_back(c);
            continue;
        }
        // Two highest S·r among the rest of the previous generation.
        int best[2] = {-1, -1};
        double bestWeight[2] = {-std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity()};
        for (int k = 0; k < int(m_population.size()); ++k) {
            if (k == i1 || k == i2)
                continue;
            const Individual &p = m_population[std::size_t(k)];
            const double w = similarity(child.x, p.x, m_bounds) * p.reliability;
            if (w > bestWeight[0]) {
                best[1] = best[0], bestWeight[1] = bestWeight[0];
                best[0] = k, bestWeight[0] = w;
            } else if (w > bestWeight[1]) {
                best[1] = k, bestWeight[1] = w;
            }
        }
        std::vector<EstimationParent> parents;
        for (int k : {i1, i2, best[0], best[1]}) {
            if (k < 0)
                continue;
            const Individual &p = m_population[std::size_t(k)];
            parents.push_back({&p.x, {p.fitness, p.reliability}});
        }
        const RatedFitness estimate = estimateFitness(child.x, parents, m_bounds);
        if (needsTrueEvaluation(estimate, m_settings.rMin, m_settings.trueEvaluationFloor, m_random)) {
            m_asked.push_back(c);
        } else {
            child.fitness = estimate.fitness;
            child.reliability = estimate.reliability;
        }
    }
}

void GeneticAlgorithm::tell(std::span<const double> fitness)
{
    if (!m_pending)
        contractViolation("GA: tell() without a pending ask()");
    if (fitness.size() != m_asked.size())
        contractViolation("GA: tell() got " + std::to_string(fitness.size()) + " fitness values for "
                          + std::to_string(m_asked.size()) + " candidates");
    for (double f : fitness)
        if (!std::isfinite(f))
            contractViolation("GA: tell() got a non-finite fitness value");

    for (std::size_t k = 0; k < fitness.size(); ++k) {
        Individual &c = m_children[std::size_t(m_asked[k])];
        c.fitness = fitness[k];
        c.reliability = 1;
        if (m_best.size() == 0 || c.fitness > m_bestFitness) {
            m_bestFitness = c.fitness;
            m_best = c.x;
        }
    }
    m_trueEvaluations += (long long)fitness.size();
    m_estimatedEvaluations += (long long)(m_children.size() - fitness.size());

    // Kept individuals first, so on ties they stay ahead of the newcomers.
    m_population.resize(std::min(m_population.size(), std::size_t(m_keep)));
    for (Individual &c : m_children)
        m_population.push_back(std::move(c));
    sortByFitness(m_population);
    m_children.clear();
    m_asked.clear();
    m_pending = false;
    ++m_iteration;
}

void GeneticAlgorithm::seedPopulation(const std::vector<Eigen::VectorXd> &points, const std::vector<double> &fitness)
{
    if (m_pending || !m_population.empty())
        contractViolation("GA: seedPopulation() must come before the first ask()");
    if (points.size() != fitness.size() || static_cast<int>(points.size()) < m_keep)
        contractViolation("GA: seedPopulation() needs at least " + std::to_string(m_keep)
                          + " points with one fitness each");
    for (std::size_t i = 0; i < points.size(); ++i) {
        if (points[i].size() != m_bounds.dimension() || !std::isfinite(fitness[i]))
            contractViolation("GA: seedPopulation() got a point of the wrong size or a non-finite fitness");
        m_population.push_back({m_bounds.clamp(points[i]), fitness[i], 1.0});
        if (m_best.size() == 0 || fitness[i] > m_bestFitness) {
            m_bestFitness = fitness[i];
            m_best = m_population.back().x;
        }
    }
    sortByFitness(m_population);
    m_seeded = true;
}

OptimizerStats GeneticAlgorithm::stats() const
{
    OptimizerStats s;
    s.iteration = m_iteration;
    s.estimatedEvaluations = m_estimatedEvaluations;
    if (m_best.size() > 0) {
        s.bestFitness = m_bestFitness;
        s.best = m_best;
    }
    if (!m_population.empty()) {
        double sum = 0;
        for (const Individual &i : m_population)
            sum += i.fitness;
        s.meanFitness = sum / double(m_population.size());
        double squares = 0;
        for (const Individual &i : m_population)
            squares += (i.fitness - s.meanFitness) * (i.fitness - s.meanFitness);
        s.stdFitness = std::sqrt(squares / double(m_population.size()));
    }
    return s;
}

std::string GeneticAlgorithm::settingsText() const
{
    const GaSettings &s = m_settings;
    return "population=" + std::to_string(s.population) + " keepFraction=" + number(s.keepFraction)
           + " mutationRate=" + number(s.mutationRate) + " sigmaXi2=" + number(s.sigmaXi2)
           + " sigmaEta2Factor=" + number(s.sigmaEta2Factor) + " fitnessEstimation="
           + (s.fitnessEstimation ? "true" : "false") + " rMin=" + number(s.rMin)
           + " trueEvaluationFloor=" + number(s.trueEvaluationFloor);
}

QJsonObject GeneticAlgorithm::saveState() const
{
    const GaSettings &s = m_settings;
    QJsonArray asked;
    for (int i : m_asked)
        asked.append(i);
    return QJsonObject{
        {"method", QString::fromStdString(std::string(method()))},
        {"dimension", m_bounds.dimension()},
        {"lower", toJson(m_bounds.lower)},
        {"upper", toJson(m_bounds.upper)},
        {"settings", QJsonObject{{"population", s.population},
                                 {"keepFraction", s.keepFraction},
                                 {"mutationRate", s.mutationRate},
                                 {"sigmaXi2", s.sigmaXi2},
                                 {"sigmaEta2Factor", s.sigmaEta2Factor},
                                 {"rMin", s.rMin},
                                 {"trueEvaluationFloor", s.trueEvaluationFloor}}},
        {"random", QString::fromStdString(m_random.state())},
        {"iteration", m_iteration},
        {"trueEvaluations", double(m_trueEvaluations)},
        {"estimatedEvaluations", double(m_estimatedEvaluations)},
        {"bestFitness", m_bestFitness},
        {"best", toJson(m_best)},
        {"population", individualsToJson(m_population)},
        {"pending", m_pending},
        {"seeded", m_seeded},
        {"children", individualsToJson(m_children)},
        {"asked", asked},
    };
}

Result<void> GeneticAlgorithm::restoreState(const QJsonObject &state)
{
    const auto fail = [](std::string message) { return plainError("GA state: " + std::move(message)); };
    const std::string method = state.value("method").toString().toStdString();
    if (method != this->method())
        return fail("method is \"" + method + "\", expected \"" + std::string(this->method()) + "\"");
    const int n = m_bounds.dimension();
    if (state.value("dimension").toInt(-1) != n)
        return fail("dimension differs from " + std::to_string(n));
    const auto lower = vectorFromJson(state.value("lower"), n), upper = vectorFromJson(state.value("upper"), n);
    if (!lower || !upper || *lower != m_bounds.lower || *upper != m_bounds.upper)
        return fail("bounds differ");

    // Everything goes into a copy first: on any error, nothing changes. The
    // steps run in order; later ones rely on what earlier ones read.
    GeneticAlgorithm next = *this;
    for (const auto step : {&GeneticAlgorithm::restoreSettings, &GeneticAlgorithm::restoreCounters,
                            &GeneticAlgorithm::restoreIndividuals, &GeneticAlgorithm::restoreBest}) {
        if (auto done = (next.*step)(state); !done)
            return fail(done.error().message);
    }
    *this = std::move(next);
    return success();
}

Result<void> GeneticAlgorithm::restoreSettings(const QJsonObject &state)
{
    const QJsonObject so = state.value("settings").toObject();
    GaSettings s;
    s.fitnessEstimation = m_settings.fitnessEstimation;
    const QJsonValue population = so.value("population");
    if (!population.isDouble() || population.toDouble() != std::floor(population.toDouble()))
        return plainError("bad settings");
    s.population = population.toInt();
    const std::pair<const char *, double *> fields[] = {
        {"keepFraction", &s.keepFraction}, {"mutationRate", &s.mutationRate}, {"sigmaXi2", &s.sigmaXi2},
        {"sigmaEta2Factor", &s.sigmaEta2Factor}, {"rMin", &s.rMin}, {"trueEvaluationFloor", &s.trueEvaluationFloor}};
    for (auto [key, field] : fields) {
        if (!so.value(key).isDouble())
            return plainError(std::string("settings.") + key + " missing");
        *field = so.value(key).toDouble();
    }
    const Result<int> keep = keepOf(m_bounds, s);
    if (!keep)
        return keep.error();
    m_keep = *keep;
    m_settings = s;
    return success();
}

Result<void> GeneticAlgorithm::restoreCounters(const QJsonObject &state)
{
    if (!m_random.setState(state.value("random").toString().toStdString()))
        return plainError("bad random generator state");
    long long iteration = 0;
    if (!readCount(state, "iteration", iteration) || iteration > std::numeric_limits<int>::max()
        || !readCount(state, "trueEvaluations", m_trueEvaluations)
        || !readCount(state, "estimatedEvaluations", m_estimatedEvaluations))
        return plainError("bad counters");
    m_iteration = int(iteration);
    m_pending = state.value("pending").toBool();
    m_seeded = state.value("seeded").toBool();
    return success();
}

// A population exists after the first tell() (or when seeded); children
// while an ask() is pending: the whole population before the first tell(),
// else the gap.
Result<void> GeneticAlgorithm::restoreIndividuals(const QJsonObject &state)
{
    const int n = m_bounds.dimension();
    // A seeded population exists before the first tell(), of any size >= keep.
    const int seededCount = static_cast<int>(state.value("population").toArray().size());
    if (m_seeded && m_iteration == 0 && (seededCount < m_keep || seededCount > 1000000))
        return plainError("bad seeded population");
    const bool hasPopulation = m_iteration > 0 || m_seeded;
    const int populationCount = m_iteration > 0 ? m_settings.population : m_seeded ? seededCount : 0;
    if (!individualsFromJson(state.value("population"), populationCount, n, m_population))
        return plainError("bad population");
    const int childCount = !m_pending ? 0 : hasPopulation ? m_settings.population - m_keep : m_settings.population;
    if (!individualsFromJson(state.value("children"), childCount, n, m_children))
        return plainError("bad pending children");
    m_asked.clear();
    for (const QJsonValue &v : state.value("asked").toArray()) {
        const int i = v.toInt(-1);
        if (!v.isDouble() || i < 0 || i >= childCount || (!m_asked.empty() && i <= m_asked.back()))
            return plainError("bad asked indices");
        m_asked.push_back(i);
    }
    return success();
}

Result<void> GeneticAlgorithm::restoreBest(const QJsonObject &state)
{
    const bool hasPopulation = m_iteration > 0 || m_seeded;
    const QJsonValue bestFitness = state.value("bestFitness");
    std::optional<Eigen::VectorXd> best = vectorFromJson(state.value("best"), hasPopulation ? m_bounds.dimension() : 0);
    if (!bestFitness.isDouble() || !std::isfinite(bestFitness.toDouble()) || !best)
        return plainError("bad best");
    m_bestFitness = bestFitness.toDouble();
    m_best = std::move(*best);
    return success();
}

} // namespace loco
