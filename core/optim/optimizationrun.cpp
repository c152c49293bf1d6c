// SPDX-License-Identifier: GPL-3.0-or-later
#include "optimizationrun.h"

#include "contract.h"
#include "structuredstarts.h"
#include "gait/simconfigjson.h"
#include "atomicfile.h"
#include "boundedfile.h"
#include "qtstring.h"

#include <QJsonArray>
#include <QJsonDocument>

#include <algorithm>
#include <chrono>
#include <numeric>

namespace loco {

namespace {

constexpr const char *kCheckpointFormat = "locostudio-checkpoint";
// 2: fitness counts distance in module lengths. A version 1 checkpoint's
// optimizer state holds fitness in metres, so it cannot be continued.
constexpr int kCheckpointVersion = 2;

QJsonArray scenarioList(const std::vector<FailureScenario> &scenarios)
{
    QJsonArray list;
    for (const FailureScenario &s : scenarios)
        list.append(qs(s.toString()));
    return list;
}

} // namespace

bool RunBudget::reached(int iteration, long long spent, double elapsedSeconds) const
{
    return (iterations > 0 && iteration >= iterations) || (evaluations > 0 && spent >= evaluations)
           || (wallSeconds > 0 && elapsedSeconds >= wallSeconds);
}

OptimizationRun::OptimizationRun(LocomotionProblem problem, std::string method, std::uint64_t seed,
                                 MethodOptions options)
    : m_problem(std::move(problem)), m_method(std::move(method)), m_seed(seed), m_options(options),
      m_random(seed ^ 0x9E3779B97F4A7C15ull)
{
    if (m_options.structuredStarts && m_options.starts.empty()) {
        m_options.starts = structuredStarts(m_problem.organism(), m_problem.kind());
        if (const auto &sharing = m_problem.sharing()) {
            for (Eigen::VectorXd &start : m_options.starts)
                start = sharing->reduce(start);
        }
    }
    const FailureTraining &t = m_problem.training();
    if (t.mode == FailureTraining::Mode::All || t.mode == FailureTraining::Mode::Random
        || t.mode == FailureTraining::Mode::Worst)
        m_combinations = stuckCombinations(m_problem.organism().moduleCount(), t.maxFailed);
    // A generation costs this many times as many true evaluations: too few
    // generations for CMA-ES to leave its start and come back (optimizerfactory.h).
    m_options.stepSearchAtStart = simulationsPerCandidate() > 1;
    m_optimizer = makeOptimizer(m_method, m_problem.bounds(), seed, m_problem.organism().name(), m_problem.kind(),
                                m_options);
    if (!m_optimizer)
        contractViolation("unknown optimization method '" + m_method + "'");
}

std::size_t OptimizationRun::simulationsPerCandidate() const
{
    const FailureTraining &t = m_problem.training();
    const std::size_t physics = m_problem.physicsCount();
    switch (t.mode) {
    case FailureTraining::Mode::None: return physics;
    case FailureTraining::Mode::Scenarios: return t.scenarios.size() * physics;
    case FailureTraining::Mode::All: return m_combinations.size() * physics;
    case FailureTraining::Mode::Random:
    case FailureTraining::Mode::Worst: return static_cast<std::size_t>(t.count) * physics;
    }
    return physics;
}

std::string OptimizationRun::settingsText() const
{
    const FailureTraining &t = m_problem.training();
    return "method=" + m_method + " " + m_optimizer->settingsText() + " failures=" + t.toString()
           + " aggregate=" + std::string(aggregateName(t.aggregate)) + rangesText() + " seed=" + std::to_string(m_seed);
}

std::string OptimizationRun::rangesText() const
{
    const auto &ranges = m_problem.ranges();
    if (!ranges)
        return {};
    return " sim_ranges=" + std::to_string(ranges->samples) + ":" + std::string(rangesAggregateName(ranges->aggregate));
}

std::vector<FailureScenario> OptimizationRun::scenariosForThisIteration()
{
    const FailureTraining &t = m_problem.training();
    switch (t.mode) {
    case FailureTraining::Mode::None: return {FailureScenario()};
    case FailureTraining::Mode::Scenarios: return t.scenarios;
    case FailureTraining::Mode::All: return m_combinations;
    case FailureTraining::Mode::Random:
    case FailureTraining::Mode::Worst: {
        if (t.mode == FailureTraining::Mode::Worst && !m_worst.empty())
            return m_worst;
        // N distinct scenarios: a partial Fisher–Yates shuffle of the pool.
        std::vector<int> order(m_combinations.size());
        std::iota(order.begin(), order.end(), 0);
        std::vector<FailureScenario> drawn;
        for (int i = 0; i < t.count; ++i) {
            const int j = i + m_random.index(static_cast<int>(order.size()) - i);
            std::swap(order[static_cast<std::size_t>(i)], order[static_cast<std::size_t>(j)]);
            drawn.push_back(m_combinations[static_cast<std::size_t>(order[static_cast<std::size_t>(i)])]);
        }
        if (t.mode == FailureTraining::Mode::Worst)
            m_worst = drawn; // until the first re-ranking
        return drawn;
    }
    }
    return {FailureScenario()};
}

void OptimizationRun::rerankWorstScenarios(Evaluator &evaluator)
{
    const FailureTraining &t = m_problem.training();
    const Eigen::VectorXd best = m_optimizer->stats().best;
    const std::vector<double> each = m_problem.evaluateEach({best}, m_combinations, evaluator).front();
    m_trueEvaluations += static_cast<long long>(m_combinations.size() * m_problem.physicsCount());
    std::vector<int> order(m_combinations.size());
    std::iota(order.begin(), order.end(), 0);
    std::stable_sort(order.begin(), order.end(), [&](int a, int b) {
        return each[static_cast<std::size_t>(a)] < each[static_cast<std::size_t>(b)];
    });
    m_worst.clear();
    for (int i = 0; i < t.count; ++i)
        m_worst.push_back(m_combinations[static_cast<std::size_t>(order[static_cast<std::size_t>(i)])]);
}

ProgressRecord OptimizationRun::step(Evaluator &evaluator)
{
    const auto start = std::chrono::steady_clock::now();
    const std::vector<FailureScenario> scenarios = scenariosForThisIteration();
    const std::vector<Eigen::VectorXd> candidates = m_optimizer->ask();
    const std::vector<double> fitness = m_problem.evaluate(candidates, scenarios, evaluator);
    m_trueEvaluations += static_cast<long long>(candidates.size() * scenarios.size() * m_problem.physicsCount());
    m_optimizer->tell(fitness);

    const FailureTraining &t = m_problem.training();
    if (t.mode == FailureTraining::Mode::Worst && (iteration() + 1) % std::max(1, t.worstPeriod) == 0)
        rerankWorstScenarios(evaluator);

    const OptimizerStats stats = m_optimizer->stats();
    ProgressRecord record;
    record.iteration = iteration() + 1;
    record.trueEvaluations = m_trueEvaluations;
    record.estimatedEvaluations = stats.estimatedEvaluations;
    record.bestFitness = stats.bestFitness;
    record.meanFitness = stats.meanFitness;
    record.stdFitness = stats.stdFitness;
    const double previous = m_history.empty() ? m_elapsedBefore : m_history.back().elapsedSeconds;
    record.elapsedSeconds = previous + std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    m_history.push_back(record);
    return record;
}

bool OptimizationRun::run(Evaluator &evaluator, const RunBudget &budget,
                          const std::function<bool(const ProgressRecord &)> &progress)
{
    const auto elapsed = [&] { return m_history.empty() ? m_elapsedBefore : m_history.back().elapsedSeconds; };
    while (!budget.reached(iteration(), m_trueEvaluations, elapsed())) {
        ProgressRecord record = step(evaluator);
        const double perIteration = record.elapsedSeconds / record.iteration;
        if (budget.iterations > 0)
            record.remainingSeconds = perIteration * std::max(0, budget.iterations - record.iteration);
        else if (budget.evaluations > 0)
            record.remainingSeconds = record.elapsedSeconds / double(record.trueEvaluations)
                                      * double(std::max(0ll, budget.evaluations - record.trueEvaluations));
        if (budget.wallSeconds > 0) {
            const double left = std::max(0.0, budget.wallSeconds - record.elapsedSeconds);
            record.remainingSeconds = record.remainingSeconds > 0 ? std::min(record.remainingSeconds, left) : left;
        }
        m_history.back().remainingSeconds = record.remainingSeconds;
        if (progress && !progress(record))
            return budget.reached(iteration(), m_trueEvaluations, elapsed());
    }
    return true;
}

QJsonObject OptimizationRun::problemIdentity(const LocomotionProblem &p)
{
    const FailureTraining &t = p.training();
    QJsonObject identity{
        {QStringLiteral("organism_name"), qs(p.organism().name())},
        {QStringLiteral("organism_hash"), qs(p.organism().contentHash())},
        {QStringLiteral("cpg"), qs(cpgKindName(p.kind()))},
        {QStringLiteral("task"), qs(taskName(p.settings().task))},
        {QStringLiteral("weights"), QJsonArray{p.settings().weights.a, p.settings().weights.b}},
        {QStringLiteral("seconds"), p.settings().duration},
        {QStringLiteral("sim_config"), simConfigToJson(p.config())},
        {QStringLiteral("failures"), qs(t.toString())},
        {QStringLiteral("aggregate"), qs(aggregateName(t.aggregate))},
        {QStringLiteral("worst_period"), t.worstPeriod},
        {QStringLiteral("sharing"), p.sharing() ? QStringLiteral("mirror") : QStringLiteral("none")},
    };
    if (t.mode == FailureTraining::Mode::Scenarios)
        identity.insert(QStringLiteral("scenarios"), scenarioList(t.scenarios));
    if (p.ranges()) // only then: a run without ranges keeps the identity it always had
        identity.insert(QStringLiteral("sim_ranges"), p.ranges()->toJson());
    return identity;
}

QJsonObject OptimizationRun::checkpoint() const
{
    QJsonArray history;
    for (const ProgressRecord &r : m_history)
        history.append(r.toJson());
    QJsonObject out{
        {QStringLiteral("format"), QLatin1String(kCheckpointFormat)},
        {QStringLiteral("version"), kCheckpointVersion},
        {QStringLiteral("tool"), QStringLiteral("loco " LOCO_VERSION)},
        {QStringLiteral("problem"), problemIdentity(m_problem)},
        {QStringLiteral("method"), qs(m_method)},
        {QStringLiteral("seed"), QString::number(m_seed)},
        {QStringLiteral("optimizer"), m_optimizer->saveState()},
        {QStringLiteral("random"), qs(m_random.state())},
        {QStringLiteral("true_evaluations"), QString::number(m_trueEvaluations)},
        {QStringLiteral("history"), history},
        {QStringLiteral("worst"), scenarioList(m_worst)},
    };
    if (m_options.rMin)
        out.insert(QStringLiteral("r_min"), *m_options.rMin);
    m_options.coefficients.insertInto(out); // what fromCheckpoint gives the continuing run
    return out;
}

Result<void> OptimizationRun::restore(const QJsonObject &c)
{
    if (c.value(QStringLiteral("format")).toString() != QLatin1String(kCheckpointFormat))
        return plainError("not a LocoStudio checkpoint");
    const int version = c.value(QStringLiteral("version")).toInt();
    if (version == 1)
        return plainError("a format 1 checkpoint: its fitness values count distance in metres, this version counts module "
                          "lengths, so the run cannot be continued; start it again");
    if (version != kCheckpointVersion)
        return plainError("unsupported checkpoint format version " + std::to_string(version) + " (this version reads "
                          + std::to_string(kCheckpointVersion) + ")");
    const QJsonObject identity = problemIdentity(m_problem);
    const QJsonObject theirs = c.value(QStringLiteral("problem")).toObject();
    for (auto it = identity.begin(); it != identity.end(); ++it) {
        if (theirs.value(it.key()) != it.value())
            return plainError("the checkpoint is for another problem: its " + it.key().toStdString() + " is "
                              + QJsonDocument(QJsonObject{{it.key(), theirs.value(it.key())}}).toJson(QJsonDocument::Compact).toStdString()
                              + ", this run's is "
                              + QJsonDocument(QJsonObject{{it.key(), it.value()}}).toJson(QJsonDocument::Compact).toStdString());
    }
    // A key only the checkpoint has (its sim_ranges, say) is another problem too.
    for (auto it = theirs.begin(); it != theirs.end(); ++it) {
        if (!identity.contains(it.key()))
            return plainError("the checkpoint is for another problem: it has " + it.key().toStdString()
                              + ", this run has none");
    }
    if (c.value(QStringLiteral("method")).toString().toStdString() != m_method
        || c.value(QStringLiteral("seed")).toString() != QString::number(m_seed))
        return plainError("the checkpoint was made by method " + c.value(QStringLiteral("method")).toString().toStdString()
                          + " with seed " + c.value(QStringLiteral("seed")).toString().toStdString() + ", not " + m_method
                          + " with seed " + std::to_string(m_seed));
    bool evaluationsOk = false;
    const long long evaluations = c.value(QStringLiteral("true_evaluations")).toString().toLongLong(&evaluationsOk);
    Random random;
    std::vector<FailureScenario> worst;
    for (const QJsonValue &v : c.value(QStringLiteral("worst")).toArray()) {
        const auto s = FailureScenario::parse(v.toString().toStdString(), m_problem.organism().moduleCount());
        if (!s)
            return plainError("corrupt checkpoint: bad scenario in \"worst\"");
        worst.push_back(*s);
    }
    if (!evaluationsOk || !random.setState(c.value(QStringLiteral("random")).toString().toStdString()))
        return plainError("corrupt checkpoint: bad \"true_evaluations\" or \"random\"");
    std::vector<ProgressRecord> history;
    for (const QJsonValue &v : c.value(QStringLiteral("history")).toArray())
        history.push_back(ProgressRecord::fromJson(v.toObject()));
    auto optimizer = makeOptimizer(m_method, m_problem.bounds(), m_seed, m_problem.organism().name(), m_problem.kind(),
                                   m_options);
    if (auto restored = optimizer->restoreState(c.value(QStringLiteral("optimizer")).toObject()); !restored)
        return plainError("corrupt checkpoint: " + restored.error().message);
    if (optimizer->stats().iteration != static_cast<int>(history.size()))
        return plainError("corrupt checkpoint: the optimizer has done " + std::to_string(optimizer->stats().iteration)
                          + " iterations but the history lists " + std::to_string(history.size()));
    m_optimizer = std::move(optimizer);
    m_random = random;
    m_worst = std::move(worst);
    m_trueEvaluations = evaluations;
    m_history = std::move(history);
    m_elapsedBefore = m_history.empty() ? 0 : m_history.back().elapsedSeconds;
    return success();
}

Result<void> saveCheckpointFile(const QJsonObject &checkpoint, const std::string &path)
{
    return writeFileAtomically(QString::fromStdString(path), QJsonDocument(checkpoint).toJson(QJsonDocument::Compact));
}

Result<QJsonObject> loadCheckpointFile(const std::string &path)
{
    const Result<QByteArray> bytes = readBoundedFile(path, files::kCheckpoint);
    if (!bytes)
        return bytes.error();
    const auto failure = [&](std::string message) { return Error{path, 0, 0, std::move(message)}; };
    QJsonParseError parseError;
    const QJsonDocument doc = QJsonDocument::fromJson(*bytes, &parseError);
    if (parseError.error != QJsonParseError::NoError)
        return failure("corrupt checkpoint: " + parseError.errorString().toStdString() + " at byte "
                       + std::to_string(parseError.offset));
    if (!doc.isObject())
        return failure("corrupt checkpoint: not a JSON object");
    return doc.object();
}

} // namespace loco
