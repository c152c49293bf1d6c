// SPDX-License-Identifier: GPL-3.0-or-later
// One optimization request for the CLI, the studio and studies: JSON round
// trip, one located message per bad field, physics reaching the problem.
#include "../support/resultsupport.h"
#include "optim/optimizationrequest.h"
#include "organism/gridfile.h"

#include <QJsonArray>

#include <gtest/gtest.h>

using namespace loco;
using loco::testsupport::succeeded;
using loco::testsupport::errorOf;
using loco::testsupport::whyNot;

namespace {

Organism robot(const char *name)
{
    return loadGridFile(std::string(LOCO_SOURCE_DIR) + "/robots/" + name + ".grid").organism;
}

OptimizationRequest everyFieldSet()
{
    OptimizationRequest s;
    s.kind = CpgKind::NonlinearTwoSided;
    s.method = "fe-ga";
    s.task = Task::RotateLeft;
    s.weights = {1.5, 0.25};
    s.sim.friction = 0.4;
    s.sim.torqueLimit = 8;
    s.sim.gain = 3;
    s.sim.dt = 0.005;
    s.iterations = 0;
    s.evaluations = 12345;
    s.minutes = 2.5;
    s.seconds = 7.5;
    s.seed = 18446744073709551557ull; // survives JSON as a string
    s.threads = 3;
    s.rMin = 0.65;
    s.trueEvaluationFloor = 0.4;
    s.vmax = 0.3;
    s.coefficients.population = 60;
    s.coefficients.mutationRate = 0.1;
    s.coefficients.keepFraction = 0.5;
    s.failures = "worst:1:2";
    s.aggregate = FailureTraining::Aggregate::Min;
    s.scenarios = std::vector<FailureScenario>{*FailureScenario::parse("", 3), *FailureScenario::parse("2:stuck=0", 3)};
    s.scenarioSource = "mine.json";
    return s;
}

// The key and message fromJson gives for `request` with `key` set to `value`.
RequestError errorFor(const QString &key, const QJsonValue &value)
{
    QJsonObject o = OptimizationRequest().toJson();
    if (key.startsWith(QLatin1String("sim."))) {
        QJsonObject sim = o.value(QStringLiteral("sim")).toObject();
        sim.insert(key.mid(4), value);
        o.insert(QStringLiteral("sim"), sim);
    } else {
        o.insert(key, value);
    }
    const auto request = OptimizationRequest::fromJson(o);
    EXPECT_FALSE(request) << key.toStdString();
    return errorOf(request);
}

} // namespace

TEST(OptimizationRequest, JsonRoundTripsEveryField)
{
    const OptimizationRequest s = everyFieldSet();
    const auto back = OptimizationRequest::fromJson(s.toJson());
    ASSERT_TRUE(back) << whyNot(back);
    EXPECT_TRUE(*back == s);
    // A project saved before physics and weights were settings reads with the defaults.
    QJsonObject old = s.toJson();
    old.remove(QStringLiteral("sim"));
    old.remove(QStringLiteral("weights"));
    old.remove(QStringLiteral("minutes"));
    const auto older = OptimizationRequest::fromJson(old);
    ASSERT_TRUE(older) << whyNot(older);
    EXPECT_EQ(older->sim, SimConfig());
    EXPECT_EQ(older->weights, FitnessWeights());
}

TEST(OptimizationRequest, EveryBadFieldIsNamedWithItsRange)
{
    struct Case
    {
        const char *key;
        QJsonValue value;
        const char *expectedKey;
        const char *message;
    };
    const Case cases[] = {
        {"cpg", QStringLiteral("sin"), "cpg", "must be sine, nonlinear, fb-nonlinear or nonlinear-2s"},
        {"method", QStringLiteral("annealing"), "method", "must be pso, fe-pso, ga, fe-ga, cmaes or hybrid, not \"annealing\""},
        {"task", QStringLiteral("jump"), "task", "must be forward, backward, rotate-left or rotate-right"},
        {"iterations", 2.5, "iterations", "must be a whole number 0..1000000"},
        {"evaluations", -1, "evaluations", "must be a whole number 0..1000000000"},
        {"minutes", -1, "minutes", "must be in [0, 100000]"},
        {"seconds", 0, "seconds", "must be in (0, 600] s"},
        {"threads", 300, "threads", "must be 0 (all cores) .. 256"},
        {"seed", QStringLiteral("-1"), "seed", "must be a non-negative integer"},
        {"r_min", 1.5, "r_min", "must be in [0, 1]"},
        {"vmax", 0, "vmax", "must be in (0, 1]"},
        {"aggregate", QStringLiteral("max"), "aggregate", "must be sum, mean or min"},
        {"weights", QJsonObject{{QStringLiteral("a"), -1}}, "weights", "a and b must be in [0, 1000]"},
        {"weights", QStringLiteral("1,2"), "weights", "must be {\"a\": A, \"b\": B} with numbers"},
        {"sim.friction", -0.1, "sim.friction", "must be in [0, 10]"},
        {"sim.torque_limit", 0, "sim.torque_limit", "must be in (0, 10000] N·m"},
        {"sim.gain", 5000, "sim.gain", "must be in (0, 1000] 1/s"},
        {"sim.dt", 0.5, "sim.dt", "must be in (0, 0.1] s"},
        {"sim.contacts_per_pair", 2.5, "sim.contacts_per_pair", "must be an integer in [1, 16]"},
        {"sim.friction", QStringLiteral("high"), "sim.friction", "must be a number"},
        {"sim.wind", 3, "sim.wind", "is not a physics setting"},
        {"starts", QStringLiteral("sideways"), "starts", "must be random or structured"},
    };
    for (const Case &c : cases) {
        const RequestError e = errorFor(QString::fromLatin1(c.key), c.value);
        EXPECT_EQ(e.key, c.expectedKey) << c.key;
        EXPECT_EQ(e.message.toStdString(), c.message) << c.key;
    }
    // Structured starts are CMA-ES's.
    QJsonObject pso = OptimizationRequest().toJson();
    pso.insert(QStringLiteral("method"), QStringLiteral("pso"));
    pso.insert(QStringLiteral("starts"), QStringLiteral("structured"));
    const RequestError startsError = errorOf(OptimizationRequest::fromJson(pso));
    EXPECT_EQ(startsError.key, "starts");
    EXPECT_EQ(startsError.message.toStdString(), "structured applies to cmaes only; use random with pso");
    // No budget at all.
    QJsonObject none = OptimizationRequest().toJson();
    none.insert(QStringLiteral("iterations"), 0);
    const RequestError e = errorOf(OptimizationRequest::fromJson(none));
    EXPECT_EQ(e.key, "iterations");
    EXPECT_EQ(e.text().toStdString(), "iterations give a budget: iterations, true evaluations or minutes");
}

TEST(OptimizationRequest, MethodCoefficientsAreCheckedForTheirMethod)
{
    const auto problemWith = [](const char *method, auto set) {
        OptimizationRequest r;
        r.method = method;
        r.structuredStarts = false;
        set(r.coefficients);
        const auto valid = r.validate();
        return valid ? std::string() : valid.error().key + ": " + valid.error().message.toStdString();
    };
    EXPECT_EQ(problemWith("pso", [](MethodCoefficients &c) { c.population = 1; }),
              "population: must be a whole number 2..10000 for pso");
    EXPECT_EQ(problemWith("ga", [](MethodCoefficients &c) { c.population = 4; }),
              "population: must be a whole number 5..10000 for ga");
    EXPECT_EQ(problemWith("hybrid", [](MethodCoefficients &c) { c.population = 30; }),
              "population: applies to pso, fe-pso, ga, fe-ga and cmaes");
    EXPECT_EQ(problemWith("ga", [](MethodCoefficients &c) { c.c1 = 1.5; }), "c1: applies to pso and fe-pso only");
    EXPECT_EQ(problemWith("fe-pso", [](MethodCoefficients &c) { c.inertia = 2.5; }), "inertia: must be in [0, 2]");
    EXPECT_EQ(problemWith("cmaes", [](MethodCoefficients &c) { c.mutationRate = 0.1; }),
              "mutation_rate: applies to ga and fe-ga only");
    EXPECT_EQ(problemWith("ga", [](MethodCoefficients &c) {
                  c.population = 6;
                  c.keepFraction = 0.3;
              }),
              "keep_fraction: population × keep fraction must keep at least 3 and replace at least 1 (keeps 2 of 6)");
    EXPECT_EQ(problemWith("pso", [](MethodCoefficients &c) { c.sigma0 = 0.1; }), "sigma0: applies to cmaes only");
    EXPECT_EQ(problemWith("cmaes", [](MethodCoefficients &c) { c.sigma0 = 0; }),
              "sigma0: must be in (0, 1] (a fraction of each parameter's range)");
    EXPECT_EQ(problemWith("fe-pso", [](MethodCoefficients &c) {
                  c.population = 12;
                  c.c1 = 1.5;
                  c.c2 = 2.5;
                  c.inertia = 0.7;
              }),
              "");
    // A JSON value of the wrong kind is named.
    const RequestError e = errorFor(QStringLiteral("c2"), QStringLiteral("two"));
    EXPECT_EQ(e.key, "c2");
    EXPECT_EQ(e.message.toStdString(), "must be a number");
}

// What the user set reaches the method, its settings text (recorded in
// every result) and the checkpoint a run continues from.
TEST(OptimizationRequest, MethodCoefficientsReachTheRunAndItsCheckpoint)
{
    struct Case
    {
        const char *method;
        MethodCoefficients coefficients;
        std::vector<std::string> expected;
        int candidatesPerIteration;
    };
    MethodCoefficients pso, ga, cmaes;
    pso.population = 7;
    pso.c1 = 1.5;
    pso.c2 = 2.5;
    pso.inertia = 0.7;
    ga.population = 12;
    ga.mutationRate = 0.125;
    ga.keepFraction = 0.5;
    cmaes.population = 9;
    cmaes.sigma0 = 0.15;
    const Case cases[] = {
        {"pso", pso, {"particles=7", "c1=1.5", "c2=2.5", "inertia=0.7"}, 7},
        {"ga", ga, {"population=12", "keepFraction=0.5", "mutationRate=0.125"}, 12},
        {"cmaes", cmaes, {"lambda=9", "sigma0=0.15"}, 9},
    };
    for (const Case &c : cases) {
        OptimizationRequest r;
        r.method = c.method;
        r.seconds = 0.2;
        r.coefficients = c.coefficients;
        ASSERT_TRUE(r.validate()) << c.method;
        const auto problem = r.problem(robot("snake3"));
        ASSERT_TRUE(problem);
        OptimizationRun run(*problem, r.method, r.seed, r.methodOptions());
        for (const std::string &key : c.expected)
            EXPECT_NE(run.settingsText().find(key), std::string::npos) << c.method << ": " << run.settingsText();
        const auto optimizer = makeOptimizer(r.method, problem->bounds(), r.seed, "snake3", r.kind, r.methodOptions());
        EXPECT_EQ(static_cast<int>(optimizer->ask().size()), c.candidatesPerIteration) << c.method;

        const auto back = OptimizationRequest::fromCheckpoint(run.checkpoint(), OptimizationRequest());
        ASSERT_TRUE(back) << whyNot(back);
        EXPECT_TRUE(back->coefficients == c.coefficients) << c.method;
    }
    // Unset values keep the thesis's (particles=20, population=150).
    OptimizationRequest thesis;
    thesis.method = "pso";
    const auto problem = thesis.problem(robot("snake3"));
    ASSERT_TRUE(problem);
    const OptimizationRun run(*problem, thesis.method, thesis.seed, thesis.methodOptions());
    EXPECT_NE(run.settingsText().find("particles=20 c1=2 c2=2 inertia=1"), std::string::npos) << run.settingsText();
    EXPECT_FALSE(thesis.toJson().contains(QStringLiteral("population")));
}

TEST(OptimizationRequest, TrainingAndProblemCarryPhysicsAndWeights)
{
    OptimizationRequest s = everyFieldSet();
    // Explicit scenarios win over the mode text, and keep where they came from.
    const auto training = s.training(3);
    ASSERT_TRUE(training) << whyNot(training);
    EXPECT_EQ(training->mode, FailureTraining::Mode::Scenarios);
    EXPECT_EQ(training->scenarios.size(), 2u);
    EXPECT_EQ(training->aggregate, FailureTraining::Aggregate::Min);
    EXPECT_EQ(training->toString(), "scenarios:mine.json");
    s.scenarios.reset();
    s.failures = "random:9:2";
    const RequestError error = errorOf(s.training(3));
    EXPECT_EQ(error.key, "failures");
    EXPECT_NE(error.message.indexOf(QLatin1String("random:9:2")), -1) << error.message.toStdString();

    s.failures = "none";
    const auto problem = s.problem(robot("snake3"));
    ASSERT_TRUE(problem) << whyNot(problem);
    EXPECT_EQ(problem->config().friction, 0.4);
    EXPECT_EQ(problem->config().dt, 0.005);
    EXPECT_EQ(problem->settings().weights, (FitnessWeights{1.5, 0.25}));
    EXPECT_EQ(problem->settings().duration, 7.5);
    EXPECT_EQ(s.budget().wallSeconds, 150.0);
    EXPECT_EQ(*s.methodOptions().vmax, 0.3);
}

TEST(OptimizationRequest, ACheckpointGivesBackWhatItOptimized)
{
    OptimizationRequest s;
    s.sim.friction = 0.5;
    s.weights = {2, 1};
    s.seconds = 1;
    s.method = "cmaes";
    s.seed = 7;
    s.scenarios = std::vector<FailureScenario>{FailureScenario()};
    const auto problem = s.problem(robot("snake3"));
    ASSERT_TRUE(problem);
    const OptimizationRun run(*problem, s.method, s.seed, s.methodOptions());
    OptimizationRequest base;
    base.iterations = 99;
    const auto back = OptimizationRequest::fromCheckpoint(run.checkpoint(), base);
    ASSERT_TRUE(back) << whyNot(back);
    EXPECT_EQ(back->sim, s.sim);
    EXPECT_EQ(back->weights, s.weights);
    EXPECT_EQ(back->method, "cmaes");
    EXPECT_EQ(back->seed, 7u);
    EXPECT_EQ(back->iterations, 99);
    ASSERT_TRUE(back->scenarios);
    EXPECT_EQ(back->scenarios->size(), 1u);
    EXPECT_FALSE(back->structuredStarts);
    EXPECT_FALSE(back->mirrorSharing);

    // Structured starts and mirror sharing come back too.
    OptimizationRequest shared = s;
    shared.structuredStarts = true;
    shared.mirrorSharing = true;
    const auto crossProblem = shared.problem(robot("cross"));
    ASSERT_TRUE(crossProblem);
    const OptimizationRun sharedRun(*crossProblem, shared.method, shared.seed, shared.methodOptions());
    const auto sharedBack = OptimizationRequest::fromCheckpoint(sharedRun.checkpoint(), base);
    ASSERT_TRUE(sharedBack) << whyNot(sharedBack);
    EXPECT_TRUE(sharedBack->structuredStarts);
    EXPECT_TRUE(sharedBack->mirrorSharing);

    // A scenario this version cannot read is reported, not dropped.
    QJsonObject checkpoint = run.checkpoint();
    QJsonObject identity = checkpoint.value(QStringLiteral("problem")).toObject();
    identity.insert(QStringLiteral("scenarios"), QJsonArray{QStringLiteral("2:melted")});
    checkpoint.insert(QStringLiteral("problem"), identity);
    const RequestError error = errorOf(OptimizationRequest::fromCheckpoint(checkpoint, base));
    EXPECT_EQ(error.key, "checkpoint scenarios");
    EXPECT_NE(error.message.indexOf(QLatin1String("2:melted")), -1) << error.message.toStdString();
}
