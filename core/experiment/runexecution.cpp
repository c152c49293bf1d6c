// SPDX-License-Identifier: GPL-3.0-or-later
#include "runexecution.h"

#include "gait/gait.h"
#include "optim/bestgait.h"
#include "optim/failurematrix.h"
#include "optim/optimizationrun.h"
#include "qtstring.h"

#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>

#include <chrono>
#include <exception>

namespace loco {

namespace {

const SettingValue *findSetting(const PlannedRun &run, std::string_view name)
{
    for (const auto &[n, v] : run.settings) {
        if (n == name)
            return &v;
    }
    return nullptr;
}

std::string settingOr(const PlannedRun &run, std::string_view name, const char *fallback)
{
    const SettingValue *v = findSetting(run, name);
    return v ? v->text : std::string(fallback);
}

// The best gait under every scenario of at most K stuck modules, healthy first.
QByteArray failuresCsv(const LocomotionProblem &problem, const Gait &gait, int maxFailed, Evaluator &evaluator)
{
    const std::vector<FailureScenario> scenarios = stuckCombinations(problem.organism().moduleCount(), maxFailed);
    const std::vector<double> fitness =
        *fitnessUnderFailures(problem.organism(), gait, problem.settings().duration, scenarios, evaluator);
    std::string csv = "scenario,failed_count,failed_modules,fitness\n";
    for (std::size_t i = 0; i < scenarios.size(); ++i) {
        std::string text = scenarios[i].toString(), modules;
        int count = 0;
        for (const auto &[id, f] : scenarios[i].failures()) {
            modules += (modules.empty() ? "" : ";") + std::to_string(id);
            ++count;
        }
        for (char &c : text) {
            if (c == ',')
                c = ';'; // keeps every field free of commas and quotes
        }
        char value[40];
        std::snprintf(value, sizeof value, "%.17g", fitness[i]);
        csv += (text.empty() ? std::string("none") : text) + ',' + std::to_string(count) + ',' + modules + ',' + value
               + '\n';
    }
    return QByteArray::fromStdString(csv);
}

} // namespace

OptimizationRequest runRequest(const Study &study, const PlannedRun &run)
{
    const ExperimentSpec &spec = study.spec();
    OptimizationRequest r; // every value was checked when the study was loaded
    r.kind = *cpgKindFromName(run.cpg);
    r.method = run.method;
    r.seed = run.seed;
    r.task = *taskFromName(settingOr(run, "task", "forward"));
    r.seconds = spec.seconds;
    r.iterations = spec.iterations;
    r.evaluations = spec.evaluations;
    r.sim = spec.sim;
    r.simRanges = spec.simRanges;
    r.weights = spec.weights;
    r.failures = settingOr(run, "failures", "none");
    r.aggregate = *aggregateFromName(settingOr(run, "aggregate", "sum"));
    if (const SettingValue *v = findSetting(run, "r_min"))
        r.rMin = v->json.toDouble();
    if (const SettingValue *v = findSetting(run, "vmax"))
        r.vmax = v->json.toDouble();
    r.structuredStarts = settingOr(run, "starts", "random") == "structured";
    r.mirrorSharing = settingOr(run, "sharing", "none") == "mirror";
    for (const auto &[name, value] : run.settings) {
        if (name.starts_with("sim."))
            setFieldValue(r.sim, *simConfigField(name.substr(4)), value.json.toDouble());
        else if (name == "weights.a")
            r.weights.a = value.json.toDouble();
        else if (name == "weights.b")
            r.weights.b = value.json.toDouble();
    }
    return r;
}

Result<RunSetup> runSetup(const Study &study, const PlannedRun &run)
{
    const OptimizationRequest request = runRequest(study, run);
    auto problem = request.problem(study.organisms()[static_cast<std::size_t>(run.robot)]);
    if (!problem)
        return plainError(run.id + ": " + problem.error().text().toStdString());
    return RunSetup{std::move(*problem), request.methodOptions()};
}

Result<std::optional<RunResult>> executeRun(const Study &study, const PlannedRun &planned, Evaluator &evaluator,
                                            const std::function<bool()> &cancelled)
{
    const ExperimentSpec &spec = study.spec();
    const auto start = std::chrono::steady_clock::now();
    Result<RunSetup> made = runSetup(study, planned);
    if (!made)
        return made.error();
    RunSetup &setup = *made;
    const MethodOptions options = setup.options;
    // What a library throws (std::bad_alloc from Eigen or a container) ends
    // this run with a message, not the whole study.
    try {
        OptimizationRun run(std::move(setup.problem), planned.method, planned.seed, options);
        RunBudget budget;
        budget.iterations = spec.iterations;
        budget.evaluations = spec.evaluations;
        const bool finished = run.run(evaluator, budget, [&](const ProgressRecord &) { return !cancelled(); });
        if (!finished)
            return std::optional<RunResult>(); // cancelled

        const LocomotionProblem &p = run.problem();
        const Gait best = bestGait(run);
        RunResult result;
        result.index = planned.index;
        std::string history = ProgressRecord::csvHeader() + "\n";
        for (const ProgressRecord &r : run.history())
            history += r.csvRow() + "\n";
        result.historyCsv = QByteArray::fromStdString(history);
        result.bestJson = QByteArray::fromStdString(gaitToJson(best));
        if (spec.kind == ExperimentSpec::Kind::Failures)
            result.failuresCsv = failuresCsv(p, best, spec.maxFailed, evaluator);

        const bool pso = planned.method == "pso" || planned.method == "fe-pso";
        const bool fe = planned.method == "fe-pso" || planned.method == "fe-ga";
        const double rMin = options.rMin.value_or(
            thesisReliabilityThreshold(planned.method, p.organism().name(), p.kind()).value_or(pso ? 0.8 : 0.7));
        QJsonObject settings{
            {QStringLiteral("r_min"), fe ? QJsonValue(rMin) : QJsonValue()},
            {QStringLiteral("vmax"), pso ? QJsonValue(options.vmax.value_or(0.2)) : QJsonValue()},
            {QStringLiteral("failures"), qs(p.training().toString())},
            {QStringLiteral("aggregate"), qs(aggregateName(p.training().aggregate))},
            {QStringLiteral("task"), qs(taskName(p.settings().task))},
        };
        QJsonObject swept;
        for (const auto &[name, value] : planned.settings) {
            swept.insert(qs(name), value.json);
            if (!settings.contains(qs(name)))
                settings.insert(qs(name), value.json); // a swept physics or weight setting
        }
        const OptimizerStats stats = run.optimizer().stats();
        const QJsonObject budgetJson = spec.iterations > 0
                                           ? QJsonObject{{QStringLiteral("iterations"), spec.iterations}}
                                           : QJsonObject{{QStringLiteral("evaluations"), static_cast<qint64>(spec.evaluations)}};
        const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        const QJsonObject runJson{
            {QStringLiteral("id"), qs(planned.id)},
            {QStringLiteral("group"), qs(planned.group)},
            {QStringLiteral("index"), static_cast<qint64>(planned.index)},
            {QStringLiteral("robot"), qs(planned.robotName)},
            {QStringLiteral("robot_hash"), qs(p.organism().contentHash())},
            {QStringLiteral("cpg"), qs(planned.cpg)},
            {QStringLiteral("method"), qs(planned.method)},
            {QStringLiteral("settings"), settings},
            {QStringLiteral("swept"), swept},
            {QStringLiteral("repeat"), planned.repeat},
            {QStringLiteral("seed"), static_cast<qint64>(planned.seed)},
            {QStringLiteral("budget"), budgetJson},
            {QStringLiteral("seconds"), spec.seconds},
            {QStringLiteral("best_fitness"), stats.bestFitness},
            {QStringLiteral("fitness_unit"), QStringLiteral("module-lengths")},
            {QStringLiteral("true_evaluations"), static_cast<qint64>(run.trueEvaluations())},
            {QStringLiteral("estimated_evaluations"), static_cast<qint64>(stats.estimatedEvaluations)},
            {QStringLiteral("iterations"), run.iteration()},
            {QStringLiteral("wall_seconds"), wall},
            {QStringLiteral("optimizer_settings"), qs(run.settingsText())},
            {QStringLiteral("request"), runRequest(study, planned).toJson()},
            {QStringLiteral("tool"), QStringLiteral("loco " LOCO_VERSION)},
        };
        result.runJson = QJsonDocument(runJson).toJson(QJsonDocument::Indented);
        return std::optional<RunResult>(std::move(result));
    } catch (const std::exception &e) {
        return plainError(planned.id + ": " + e.what());
    }
}

} // namespace loco
