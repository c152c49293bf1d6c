// SPDX-License-Identifier: GPL-3.0-or-later
#include "cmaes.h"

#include "contract.h"
#include "jsonvector.h"

#include <Eigen/Eigenvalues>
#include <QJsonArray>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <numeric>
#include <optional>
#include <string>

namespace loco {

namespace {

// σ stays within these (normalized coordinates, box width 1): a safety net
// against underflow after very long runs and overflow on flat fitness.
constexpr double kMinSigma = 1e-100;
constexpr double kMaxSigma = 1e3;
// Smallest eigenvalue kept, relative to σ² (as in Hansen's reference code).
constexpr double kMinEigenvalue = 1e-20;

Eigen::VectorXd clamp01(const Eigen::VectorXd &x)
{
    return x.cwiseMax(0.0).cwiseMin(1.0);
}

// Checkpoint doubles that may be ±inf or NaN (JSON numbers cannot).
QJsonValue numberToJson(double v)
{
    if (std::isfinite(v))
        return v;
    return QString::fromLatin1(std::isnan(v) ? "nan" : (v > 0 ? "inf" : "-inf"));
}

std::optional<double> numberFromJson(const QJsonValue &v)
{
    if (v.isDouble())
        return v.toDouble();
    const QString s = v.toString();
    if (s == QLatin1String("inf"))
        return std::numeric_limits<double>::infinity();
    if (s == QLatin1String("-inf"))
        return -std::numeric_limits<double>::infinity();
    if (s == QLatin1String("nan"))
        return std::numeric_limits<double>::quiet_NaN();
    return std::nullopt;
}

std::optional<long long> integerFromJson(const QJsonValue &v)
{
    if (!v.isDouble())
        return std::nullopt;
    const double d = v.toDouble();
    if (d < 0 || d != std::floor(d) || d > 9.0e15)
        return std::nullopt;
    return v.toInteger();
}

} // namespace

Cmaes::Cmaes(Bounds bounds, CmaesSettings settings, std::uint64_t seed)
    : m_bounds(std::move(bounds)), m_random(seed)
{
    m_n = m_bounds.dimension();
    if (m_n < 1 || m_bounds.upper.size() != m_n)
        contractViolation("cmaes: the box needs matching lower and upper bounds of dimension >= 1");
    if (!m_bounds.lower.allFinite() || !m_bounds.upper.allFinite() || (m_bounds.upper - m_bounds.lower).minCoeff() < 0)
        contractViolation("cmaes: the box bounds must be finite with lower <= upper");
    const Eigen::VectorXd range = m_bounds.range();
    m_scale = range.unaryExpr([](double r) { return r > 0 ? r : 1.0; });

    m_lambda = settings.lambda == 0 ? 4 + static_cast<int>(std::floor(3 * std::log(double(m_n)))) : settings.lambda;
    if (m_lambda < 2)
        contractViolation("cmaes: lambda must be 0 (default) or at least 2");
    if (!(settings.sigma0 > 0) || !std::isfinite(settings.sigma0))
        contractViolation("cmaes: sigma0 must be positive");
    m_sigma0 = settings.sigma0;
    m_mu = m_lambda / 2;

    Eigen::VectorXd start = Eigen::VectorXd::Constant(m_n, 0.5);
    if (settings.start.size() != 0) {
        if (settings.start.size() != m_n || !settings.start.allFinite())
            contractViolation("cmaes: the start point must be finite and match the box dimension");
        m_startGiven = true;
        start = clamp01((m_bounds.clamp(settings.start) - m_bounds.lower).cwiseQuotient(m_scale));
    }
    if (settings.startFitness) {
        if (!m_startGiven || !std::isfinite(*settings.startFitness))
            contractViolation("cmaes: a start fitness needs a start point and must be finite");
        m_startFitness = settings.startFitness;
    }

    // Tutorial defaults (Hansen 2016, Table 1), positive weights only.
    const double n = m_n;
    m_weights.resize(m_mu);
    for (int i = 0; i < m_mu; ++i)
        m_weights[i] = std::log((m_lambda + 1) / 2.0) - std::log(i + 1.0);
    m_weights /= m_weights.sum();
    m_muEff = 1.0 / m_weights.squaredNorm();
    m_cSigma = (m_muEff + 2) / (n + m_muEff + 5);
    m_dSigma = 1 + 2 * std::max(0.0, std::sqrt((m_muEff - 1) / (n + 1)) - 1) + m_cSigma;
    m_cc = (4 + m_muEff / n) / (n + 4 + 2 * m_muEff / n);
    m_c1 = 2 / ((n + 1.3) * (n + 1.3) + m_muEff);
    m_cMu = std::min(1 - m_c1, 2 * (m_muEff - 2 + 1 / m_muEff) / ((n + 2) * (n + 2) + m_muEff));
    m_chiN = std::sqrt(n) * (1 - 1 / (4 * n) + 1 / (21 * n * n));

    m_s.mean = start;
    m_s.sigma = m_sigma0;
    m_s.C = Eigen::MatrixXd::Identity(m_n, m_n);
    m_s.B = Eigen::MatrixXd::Identity(m_n, m_n);
    m_s.D = Eigen::VectorXd::Ones(m_n);
    m_s.pathSigma = Eigen::VectorXd::Zero(m_n);
    m_s.pathC = Eigen::VectorXd::Zero(m_n);
    m_s.gamma = Eigen::VectorXd::Zero(m_n);
    m_s.searchingStep = m_startFitness.has_value();
}

Eigen::VectorXd Cmaes::toBox(const Eigen::VectorXd &normalized) const
{
    // The final clamp absorbs rounding in lower + 1 * range.
    return m_bounds.clamp(m_bounds.lower + clamp01(normalized).cwiseProduct(m_bounds.range()));
}

std::vector<Eigen::VectorXd> Cmaes::ask()
{
    if (m_s.pending.empty()) {
        m_s.pending.reserve(m_lambda);
        Eigen::VectorXd z(m_n);
        for (int k = 0; k < m_lambda; ++k) {
            for (int j = 0; j < m_n; ++j)
                z[j] = m_random.normal();
            m_s.pending.push_back(m_s.B * m_s.D.cwiseProduct(z));
        }
    }
    std::vector<Eigen::VectorXd> points;
    points.reserve(m_lambda);
    for (const Eigen::VectorXd &y : m_s.pending)
        points.push_back(toBox(m_s.mean + m_s.sigma * y));
    return points;
}

void Cmaes::updateBoundaryWeights(const std::vector<double> &objective)
{
    // Hansen et al. 2009 with pycma's current weight rule.
    const double n = m_n;
    const Eigen::VectorXd variances = m_s.sigma * m_s.sigma * m_s.C.diagonal();
    const Eigen::VectorXd outside =
        (m_s.mean - clamp01(m_s.mean)).cwiseQuotient(variances.cwiseSqrt().cwiseMax(1e-300));

    // The fitness spread per unit variance sets the penalty's scale.
    std::vector<double> sorted = objective;
    std::sort(sorted.begin(), sorted.end());
    const int l = m_lambda + 1;
    const auto at = [&](int i) { return sorted[static_cast<std::size_t>(std::min(i, m_lambda - 1))]; };
    const double spread = (at(3 * l / 4) - at(l / 4)) / variances.mean();
    auto &history = m_s.spreadHistory;
    if (std::isfinite(spread) && spread > 0)
        history.insert(history.begin(), spread);
    else if (spread == std::numeric_limits<double>::infinity() && !history.empty())
        history.insert(history.begin(), *std::max_element(history.begin(), history.end()));
    if (double(history.size()) > 20 + 3 * n / m_lambda)
        history.pop_back();
    if (history.empty())
        return; // no usable spread yet: no penalty

    std::vector<double> h = history;
    std::sort(h.begin(), h.end());
    const std::size_t mid = h.size() / 2;
    const double dfit = h.size() % 2 ? h[mid] : (h[mid - 1] + h[mid]) / 2;
    const double damp = std::min(1.0, m_muEff / 10 / n);

    // (Re)initialized when the mean first leaves the box, and once more at
    // the second generation, whose spread is more representative.
    if ((outside.array() != 0).any() && (!m_s.gammaSet || m_s.generation - m_s.stepHalvings == 1)) {
        m_s.gamma.setConstant(2 * dfit);
        m_s.gammaSet = true;
    }
    if (!m_s.gammaSet)
        return;
    const double tolerance = 3 * std::max(1.0, std::sqrt(n) / m_muEff);
    for (int i = 0; i < m_n; ++i) {
        const double excess = std::abs(outside[i]) - tolerance;
        if (excess > 0)
            m_s.gamma[i] *= std::pow(std::exp(std::tanh(excess / 3) / 2), damp);
        if (m_s.gamma[i] > 5 * dfit)
            m_s.gamma[i] *= std::pow(std::exp(-1.0 / 3), damp);
    }
}

// A structured start is usually far better than anything σ₀ around it,
// and cumulative step-size adaptation shrinks σ by a few per cent a
// generation: the mean wanders off and needs many generations to come back
// to the start's level (snake5 healthy: the wave's 3.29 is first passed in
// the 59th of 84 generations), more than a run whose candidates each cost
// several simulations can afford (docs/optimization.md). So while no
// sample reaches the start, the mean stays there and σ halves; true when
// this generation was spent that way.
bool Cmaes::halveAtStart(std::span<const double> fitness)
{
    if (!m_s.searchingStep)
        return false;
    const bool reached = std::any_of(fitness.begin(), fitness.end(), [&](double f) { return f >= *m_startFitness; });
    if (reached || m_s.stepHalvings >= kMaxStartHalvings) {
        m_s.searchingStep = false;
        return false;
    }
    m_s.sigma /= 2;
    ++m_s.stepHalvings;
    ++m_s.generation;
    m_s.evaluations += m_lambda;
    m_s.eigenAt = m_s.evaluations; // C is untouched: its decomposition is current
    m_s.pending.clear();
    return true;
}

void Cmaes::decompose()
{
    m_s.eigenAt = m_s.evaluations;
    m_s.C = (m_s.C + m_s.C.transpose()) / 2;
    Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> solver(m_s.C);
    if (solver.info() != Eigen::Success || !solver.eigenvalues().allFinite() || !solver.eigenvectors().allFinite())
        return; // keep the last good decomposition
    m_s.B = solver.eigenvectors();
    m_s.D = solver.eigenvalues().cwiseMax(kMinEigenvalue).cwiseSqrt();
}

void Cmaes::tell(std::span<const double> fitness)
{
    if (m_s.pending.empty())
        contractViolation("cmaes: tell() without a preceding ask()");
    if (fitness.size() != static_cast<std::size_t>(m_lambda))
        contractViolation("cmaes: tell() needs " + std::to_string(m_lambda) + " fitness values, got "
                          + std::to_string(fitness.size()));
    const auto lambda = static_cast<std::size_t>(m_lambda);
    const double n = m_n;

    std::vector<Eigen::VectorXd> samples(lambda);
    std::vector<double> objective(lambda); // minimized; NaN ranks last
    double sum = 0;
    for (std::size_t k = 0; k < lambda; ++k) {
        samples[k] = m_s.mean + m_s.sigma * m_s.pending[k];
        objective[k] = std::isnan(fitness[k]) ? std::numeric_limits<double>::infinity() : -fitness[k];
        sum += fitness[k];
        if (fitness[k] > m_s.bestFitness || (!m_s.hasBest && !std::isnan(fitness[k]))) {
            m_s.hasBest = true;
            m_s.bestFitness = fitness[k];
            m_s.best = toBox(samples[k]);
        }
    }
    m_s.meanFitness = sum / m_lambda;
    double squares = 0;
    for (double f : fitness)
        squares += (f - m_s.meanFitness) * (f - m_s.meanFitness);
    m_s.stdFitness = std::sqrt(squares / m_lambda);
    if (halveAtStart(fitness))
        return;

    updateBoundaryWeights(objective);
    std::vector<double> ranked = objective;
    if (m_s.gammaSet)
        for (std::size_t k = 0; k < lambda; ++k) {
            const Eigen::VectorXd cut = samples[k] - clamp01(samples[k]);
            ranked[k] += m_s.gamma.dot(cut.cwiseAbs2()) / n;
        }
    std::vector<std::size_t> order(lambda);
    std::iota(order.begin(), order.end(), std::size_t{0});
    std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return ranked[a] < ranked[b]; });

    // Recombination and the two evolution paths, with the unrepaired steps.
    Eigen::VectorXd yw = Eigen::VectorXd::Zero(m_n);
    for (int i = 0; i < m_mu; ++i)
        yw += m_weights[i] * m_s.pending[order[static_cast<std::size_t>(i)]];
    m_s.mean += m_s.sigma * yw;
    const Eigen::VectorXd whitened = m_s.B * (m_s.B.transpose() * yw).cwiseQuotient(m_s.D);
    m_s.pathSigma = (1 - m_cSigma) * m_s.pathSigma + std::sqrt(m_cSigma * (2 - m_cSigma) * m_muEff) * whitened;
    m_s.evaluations += m_lambda;
    ++m_s.generation;
    const int updates = m_s.generation - m_s.stepHalvings; // the paths started with the first update
    const double pathNorm = m_s.pathSigma.norm();
    const bool hSigma = pathNorm / std::sqrt(1 - std::pow(1 - m_cSigma, 2.0 * updates))
                        < (1.4 + 2 / (n + 1)) * m_chiN;
    m_s.pathC = (1 - m_cc) * m_s.pathC + (hSigma ? std::sqrt(m_cc * (2 - m_cc) * m_muEff) : 0.0) * yw;

    // Rank-one and rank-μ update; δ(h_σ) makes up for the stalled path.
    const double delta = hSigma ? 0.0 : m_cc * (2 - m_cc);
    Eigen::MatrixXd rankMu = Eigen::MatrixXd::Zero(m_n, m_n);
    for (int i = 0; i < m_mu; ++i) {
        const Eigen::VectorXd &y = m_s.pending[order[static_cast<std::size_t>(i)]];
        rankMu.noalias() += m_weights[i] * y * y.transpose();
    }
    m_s.C = (1 + m_c1 * delta - m_c1 - m_cMu) * m_s.C + m_c1 * m_s.pathC * m_s.pathC.transpose() + m_cMu * rankMu;

    m_s.sigma *= std::exp(m_cSigma / m_dSigma * (pathNorm / m_chiN - 1));
    m_s.sigma = std::isfinite(m_s.sigma) ? std::clamp(m_s.sigma, kMinSigma, kMaxSigma) : kMaxSigma;

    // O(n²) per sample on average: decompose only every few generations.
    if (double(m_s.evaluations - m_s.eigenAt) > m_lambda / (m_c1 + m_cMu) / n / 10)
        decompose();
    m_s.pending.clear();
}

OptimizerStats Cmaes::stats() const
{
    OptimizerStats s;
    s.iteration = m_s.generation;
    if (m_s.hasBest) {
        s.bestFitness = m_s.bestFitness;
        s.best = m_s.best;
    }
    s.meanFitness = m_s.meanFitness;
    s.stdFitness = m_s.stdFitness;
    s.estimatedEvaluations = 0;
    return s;
}

std::string Cmaes::settingsText() const
{
    char text[160];
    std::snprintf(text, sizeof text, "lambda=%d mu=%d sigma0=%g start=%s bounds=penalty", m_lambda, m_mu, m_sigma0,
                  m_startGiven ? "given" : "centre");
    // Only a search that does it says so: other runs' records stay as they were.
    return std::string(text) + (m_startFitness ? " step_search=halve-at-start" : "");
}

QJsonObject Cmaes::saveState() const
{
    QJsonObject o;
    o[QStringLiteral("method")] = QString::fromLatin1(method().data(), static_cast<qsizetype>(method().size()));
    o[QStringLiteral("dimension")] = m_n;
    o[QStringLiteral("lambda")] = m_lambda;
    o[QStringLiteral("mean")] = toJson(m_s.mean);
    o[QStringLiteral("sigma")] = m_s.sigma;
    o[QStringLiteral("C")] = toJson(m_s.C);
    o[QStringLiteral("B")] = toJson(m_s.B);
    o[QStringLiteral("D")] = toJson(m_s.D);
    o[QStringLiteral("pathSigma")] = toJson(m_s.pathSigma);
    o[QStringLiteral("pathC")] = toJson(m_s.pathC);
    o[QStringLiteral("evaluations")] = static_cast<qint64>(m_s.evaluations);
    o[QStringLiteral("eigenAt")] = static_cast<qint64>(m_s.eigenAt);
    o[QStringLiteral("generation")] = m_s.generation;
    QJsonArray pending;
    for (const Eigen::VectorXd &y : m_s.pending)
        pending.append(toJson(y));
    o[QStringLiteral("pending")] = pending;
    o[QStringLiteral("gamma")] = toJson(m_s.gamma);
    o[QStringLiteral("gammaSet")] = m_s.gammaSet;
    QJsonArray history;
    for (double v : m_s.spreadHistory)
        history.append(v);
    o[QStringLiteral("spreadHistory")] = history;
    o[QStringLiteral("hasBest")] = m_s.hasBest;
    o[QStringLiteral("bestFitness")] = numberToJson(m_s.bestFitness);
    if (m_s.hasBest)
        o[QStringLiteral("best")] = toJson(m_s.best);
    o[QStringLiteral("meanFitness")] = numberToJson(m_s.meanFitness);
    o[QStringLiteral("stdFitness")] = numberToJson(m_s.stdFitness);
    o[QStringLiteral("random")] = QString::fromStdString(m_random.state());
    if (m_startFitness) {
        o[QStringLiteral("stepSearch")] = QJsonObject{{QStringLiteral("searching"), m_s.searchingStep},
                                                      {QStringLiteral("halvings"), m_s.stepHalvings}};
    }
    return o;
}

Result<void> Cmaes::restoreState(const QJsonObject &o)
{
    const auto fail = [&](const std::string &what) { return plainError("cmaes checkpoint: " + what); };
    if (o.value(QStringLiteral("method")).toString() != QLatin1String("cmaes"))
        return fail("method is '" + o.value(QStringLiteral("method")).toString().toStdString() + "', not 'cmaes'");
    if (o.value(QStringLiteral("dimension")).toInt(-1) != m_n)
        return fail("dimension " + std::to_string(o.value(QStringLiteral("dimension")).toInt(-1)) + ", optimizer has "
                    + std::to_string(m_n));
    if (o.value(QStringLiteral("lambda")).toInt(-1) != m_lambda)
        return fail("lambda " + std::to_string(o.value(QStringLiteral("lambda")).toInt(-1)) + ", optimizer has "
                    + std::to_string(m_lambda));

    // Read into a fresh state: on any error this optimizer is unchanged.
    State s;
    for (const auto step : {&Cmaes::restoreDistribution, &Cmaes::restoreCounters, &Cmaes::restoreSamples,
                            &Cmaes::restoreStatistics, &Cmaes::restoreStepSearch}) {
        const std::string problem = (this->*step)(o, s);
        if (!problem.empty())
            return fail(problem);
    }
    Random random;
    if (!random.setState(o.value(QStringLiteral("random")).toString().toStdString()))
        return fail("malformed random generator state");

    m_s = std::move(s);
    m_random = random;
    return success();
}

// The search distribution: mean, step size, covariance and its eigen
// decomposition, the evolution paths.
std::string Cmaes::restoreDistribution(const QJsonObject &o, State &s) const
{
    const auto vec = [&](const char *key, Eigen::VectorXd &out) {
        auto v = vectorFromJson(o.value(QLatin1String(key)), m_n);
        if (!v || !v->allFinite())
            return false;
        out = *v;
        return true;
    };
    const auto mat = [&](const char *key, Eigen::MatrixXd &out) {
        auto m = matrixFromJson(o.value(QLatin1String(key)), m_n, m_n);
        if (!m || !m->allFinite())
            return false;
        out = *m;
        return true;
    };
    if (!vec("mean", s.mean) || !mat("C", s.C) || !mat("B", s.B) || !vec("D", s.D) || !vec("pathSigma", s.pathSigma)
        || !vec("pathC", s.pathC) || !vec("gamma", s.gamma))
        return "missing or malformed mean, C, B, D, paths or gamma";
    if (!(s.D.minCoeff() > 0))
        return "D must be positive";
    const QJsonValue sigma = o.value(QStringLiteral("sigma"));
    s.sigma = sigma.toDouble(-1);
    if (!sigma.isDouble() || !(s.sigma > 0) || !std::isfinite(s.sigma))
        return "sigma must be a positive number";
    return {};
}

std::string Cmaes::restoreCounters(const QJsonObject &o, State &s) const
{
    const auto evaluations = integerFromJson(o.value(QStringLiteral("evaluations")));
    const auto eigenAt = integerFromJson(o.value(QStringLiteral("eigenAt")));
    const auto generation = integerFromJson(o.value(QStringLiteral("generation")));
    if (!evaluations || !eigenAt || !generation || *eigenAt > *evaluations || *generation > 2000000000)
        return "malformed evaluation or generation counters";
    s.evaluations = *evaluations;
    s.eigenAt = *eigenAt;
    s.generation = static_cast<int>(*generation);
    return {};
}

// The generation's samples still waiting for fitness, and the step-size
// history the stall test looks at.
std::string Cmaes::restoreSamples(const QJsonObject &o, State &s) const
{
    const QJsonArray pending = o.value(QStringLiteral("pending")).toArray();
    if (!o.value(QStringLiteral("pending")).isArray() || (!pending.isEmpty() && pending.size() != m_lambda))
        return "pending samples must be empty or " + std::to_string(m_lambda);
    for (const QJsonValue &p : pending) {
        auto y = vectorFromJson(p, m_n);
        if (!y || !y->allFinite())
            return "malformed pending sample";
        s.pending.push_back(*y);
    }
    s.gammaSet = o.value(QStringLiteral("gammaSet")).toBool();
    if (!o.value(QStringLiteral("spreadHistory")).isArray())
        return "missing spreadHistory";
    for (const QJsonValue &v : o.value(QStringLiteral("spreadHistory")).toArray()) {
        if (!v.isDouble() || !(v.toDouble() > 0) || !std::isfinite(v.toDouble()))
            return "malformed spreadHistory";
        s.spreadHistory.push_back(v.toDouble());
    }
    return {};
}

std::string Cmaes::restoreStatistics(const QJsonObject &o, State &s) const
{
    s.hasBest = o.value(QStringLiteral("hasBest")).toBool();
    const auto bestFitness = numberFromJson(o.value(QStringLiteral("bestFitness")));
    const auto meanFitness = numberFromJson(o.value(QStringLiteral("meanFitness")));
    const auto stdFitness = numberFromJson(o.value(QStringLiteral("stdFitness")));
    if (!bestFitness || !meanFitness || !stdFitness)
        return "malformed fitness statistics";
    s.bestFitness = *bestFitness;
    s.meanFitness = *meanFitness;
    s.stdFitness = *stdFitness;
    if (s.hasBest) {
        auto best = vectorFromJson(o.value(QStringLiteral("best")), m_n);
        if (!best)
            return "malformed best position";
        s.best = *best;
    }
    return {};
}

// The step search at a start of known fitness: present exactly when this
// optimizer does one.
std::string Cmaes::restoreStepSearch(const QJsonObject &o, State &s) const
{
    const QJsonValue value = o.value(QStringLiteral("stepSearch"));
    if (!m_startFitness)
        return value.isUndefined() ? std::string() : "a step search at the start, which this search does not do";
    if (!value.isObject())
        return "no step search at the start (written by a version without it: start the run again)";
    const QJsonObject search = value.toObject();
    const auto halvings = integerFromJson(search.value(QStringLiteral("halvings")));
    if (!search.value(QStringLiteral("searching")).isBool() || !halvings || *halvings > kMaxStartHalvings
        || *halvings > s.generation)
        return "malformed step search at the start";
    s.searchingStep = search.value(QStringLiteral("searching")).toBool();
    s.stepHalvings = static_cast<int>(*halvings);
    return {};
}

} // namespace loco
