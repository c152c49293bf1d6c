// SPDX-License-Identifier: GPL-3.0-or-later
// Study specs: located errors, run enumeration and seeding, the shipped specs.
#include "../support/resultsupport.h"
#include "experiment/experimentspec.h"
#include "experiment/plannedrun.h"
#include "experiment/runexecution.h"
#include "experiment/study.h"

#include <QDir>
#include <QDirIterator>
#include <QTemporaryDir>

#include <gtest/gtest.h>

#include <map>
#include <set>

namespace loco {
namespace {

const std::string kSourceDir = LOCO_SOURCE_DIR;

Error specError(const std::string &text)
{
    const auto spec = parseExperimentSpec(QByteArray::fromStdString(text), "spec.json");
    EXPECT_FALSE(spec) << text;
    return testsupport::errorOf(spec);
}

std::string minimal(const std::string &extra = {})
{
    return R"({"name": "t", "kind": "comparison", "robots": ["snake3"], "cpgs": ["sine"], "methods": ["pso"],
 "budget": {"iterations": 2})" + extra + "}";
}

TEST(Spec, MalformedJsonIsLocated)
{
    const Error e = specError("{\n  \"name\": \"x\",\n  \"kind\": ,\n}");
    EXPECT_EQ(e.file, "spec.json");
    EXPECT_EQ(e.line, 3);
    EXPECT_GT(e.column, 1);
    EXPECT_NE(e.message.find("malformed JSON"), std::string::npos) << e.message;
    EXPECT_EQ(e.toString().rfind("spec.json:3:", 0), 0u) << e.toString();
}

TEST(Spec, UnknownKeyIsNamedAndLocated)
{
    const Error e = specError(minimal(",\n  \"repeat\": 5"));
    EXPECT_EQ(e.line, 3);
    EXPECT_EQ(e.column, 3);
    EXPECT_NE(e.message.find("unknown key \"repeat\""), std::string::npos) << e.message;
    EXPECT_NE(e.message.find("repeats"), std::string::npos) << "lists the keys a spec has: " << e.message;
}

TEST(Spec, BadValuesAreExplained)
{
    EXPECT_NE(specError(minimal(R"(, "settings": {"rmin": [1]})")).message.find("unknown setting \"rmin\""),
              std::string::npos);
    EXPECT_NE(specError(R"({"name": "t", "kind": "race", "robots": ["a"], "cpgs": ["sine"], "methods": ["pso"],
 "budget": {"iterations": 2}})").message.find("\"kind\" must be"), std::string::npos);
    EXPECT_NE(specError(R"({"name": "t", "kind": "sweep", "robots": ["a"], "cpgs": ["sine"], "methods": ["de"],
 "budget": {"iterations": 2}})").message.find("unknown method \"de\""), std::string::npos);
    EXPECT_NE(specError(R"({"name": "t", "kind": "sweep", "robots": ["a"], "cpgs": ["cosine"], "methods": ["pso"],
 "budget": {"iterations": 2}})").message.find("unknown CPG kind \"cosine\""), std::string::npos);
    EXPECT_NE(specError(minimal(R"(, "settings": {"vmax": [0.1, 2]})")).message.find("vmax values"), std::string::npos);
    EXPECT_NE(specError(minimal(R"(, "settings": {"r_min": [0.8]})")).message.find("applies to fe-pso and fe-ga"),
              std::string::npos);
    EXPECT_NE(specError(minimal(R"(, "settings": {"failures": ["sometimes"]})")).message.find("bad failures value"),
              std::string::npos);
    EXPECT_NE(specError(minimal(R"(, "settings": {"failures": ["none"]}, "baseline": {"failures": "all:1"})"))
                  .message.find("not among its swept values"),
              std::string::npos);
    EXPECT_NE(specError(R"({"name": "t", "kind": "sweep", "robots": ["a"], "cpgs": ["sine"], "methods": ["pso"],
 "budget": {"iterations": 2, "evaluations": 5}})").message.find("\"budget\" must be"), std::string::npos);
    EXPECT_NE(specError(R"({"kind": "sweep"})").message.find("missing key \"name\""), std::string::npos);
}

ExperimentSpec grid()
{
    auto spec = parseExperimentSpec(R"({"name": "g", "kind": "sweep", "base_seed": 99, "repeats": 3,
        "robots": ["snake3", "snake5"], "cpgs": ["sine", "nonlinear"], "methods": ["fe-pso", "fe-ga"],
        "budget": {"iterations": 30}, "settings": {"r_min": [1, 0.95, 0.8], "failures": ["none", "all:1"]}})",
                                    "g.json");
    EXPECT_TRUE(spec) << testsupport::whyNot(spec);
    return *spec;
}

TEST(Plan, EveryCombinationOnceWithReadableIds)
{
    const std::vector<PlannedRun> runs = enumerateRuns(grid(), {"snake3", "snake5"});
    ASSERT_EQ(runs.size(), 2u * 2 * 2 * 3 * 2 * 3);
    std::set<std::string> ids, groups;
    for (const PlannedRun &r : runs) {
        ids.insert(r.id);
        groups.insert(r.group);
        EXPECT_EQ(r.id.find_first_not_of("abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789._=-"),
                  std::string::npos)
            << r.id;
    }
    EXPECT_EQ(ids.size(), runs.size());
    EXPECT_EQ(groups.size(), runs.size() / 3);
    EXPECT_EQ(runs.front().id, "snake3-sine-fe-pso-r_min=1-failures=none-rep01");
    EXPECT_EQ(runs[5].id, "snake3-sine-fe-pso-r_min=1-failures=all_1-rep03");
    EXPECT_EQ(runs[5].group, "snake3-sine-fe-pso-r_min=1-failures=all_1");
    EXPECT_EQ(runs.back().id, "snake5-nonlinear-fe-ga-r_min=0.8-failures=all_1-rep03");
}

TEST(Plan, SeedsAreStableAndIndependentOfListOrder)
{
    const std::vector<PlannedRun> runs = enumerateRuns(grid(), {"snake3", "snake5"});
    // Pinned: a change here breaks re-running published runs alone.
    EXPECT_EQ(canonicalCoordinates(runs.front()), "cpg=sine\nfailures=none\nmethod=fe-pso\nr_min=1\nrepeat=1\nrobot=snake3\n");
    EXPECT_EQ(runs.front().seed, 1568745282237828u); // SHA-256 of that text, first 8 bytes, XOR 99, 53 bits
    EXPECT_EQ(deriveRunSeed(0, "robot=snake5\n"), deriveRunSeed(0, "robot=snake5\n"));
    EXPECT_EQ(deriveRunSeed(1, "a") ^ deriveRunSeed(0, "a"), 1u);
    EXPECT_LT(runs.front().seed, std::uint64_t(1) << 53);
    std::set<std::uint64_t> seeds;
    for (const PlannedRun &r : runs)
        seeds.insert(r.seed);
    EXPECT_EQ(seeds.size(), runs.size());

    // The same coordinates in a spec listing things in another order get the same seed.
    const auto reordered = parseExperimentSpec(R"({"name": "g", "kind": "sweep", "base_seed": 99, "repeats": 3,
        "robots": ["snake5", "snake3"], "cpgs": ["nonlinear", "sine"], "methods": ["fe-ga", "fe-pso"],
        "budget": {"iterations": 30}, "settings": {"failures": ["all:1", "none"], "r_min": [0.8, 0.95, 1]}})",
                                               "r.json");
    ASSERT_TRUE(reordered) << testsupport::whyNot(reordered);
    std::map<std::string, std::uint64_t> byCoordinates;
    for (const PlannedRun &r : enumerateRuns(*reordered, {"snake5", "snake3"}))
        byCoordinates[canonicalCoordinates(r)] = r.seed;
    for (const PlannedRun &r : runs)
        EXPECT_EQ(byCoordinates.at(canonicalCoordinates(r)), r.seed) << r.id;
}

TEST(Plan, RobotsResolveByNameAndFailuresMustFit)
{
    const auto study = Study::fromBytes(R"({"name": "t", "kind": "failures", "robots": ["snake3", "robots/cross.grid"],
        "cpgs": ["sine"], "methods": ["pso"], "budget": {"iterations": 1}, "settings": {"failures": ["none", "all:2"]}})",
                                        "t.json", kSourceDir);
    ASSERT_TRUE(study) << testsupport::whyNot(study);
    EXPECT_EQ(study->organisms().size(), 2u);
    EXPECT_EQ(study->spec().maxFailed, 2);
    EXPECT_EQ(study->runs().front().robotName, "snake3");

    Errors errors = testsupport::errorOf(Study::fromBytes(R"({"name": "t", "kind": "failures", "robots": ["snake3"],
        "cpgs": ["sine"], "methods": ["pso"], "budget": {"iterations": 1}, "settings": {"failures": ["all:4"]}})",
                                                          "t.json", kSourceDir));
    ASSERT_FALSE(errors.empty());
    EXPECT_NE(errors.front().message.find("does not fit robot snake3"), std::string::npos) << errors.front().message;

    errors = testsupport::errorOf(
        Study::fromBytes(minimal().replace(minimal().find("snake3"), 6, "snake9").c_str(), "t.json", kSourceDir));
    ASSERT_FALSE(errors.empty());
    EXPECT_NE(errors.front().message.find("robot \"snake9\" not found"), std::string::npos);
}

// The opt-in fast solver is a physics setting like any other in a spec.
TEST(Spec, SimChoosesTheSolver)
{
    const auto spec = parseExperimentSpec(QByteArray::fromStdString(minimal(R"(, "sim": {"solver": "quickstep", "friction": 0.5})")),
                                          "spec.json");
    ASSERT_TRUE(spec) << testsupport::whyNot(spec);
    EXPECT_EQ(spec->sim.solver, StepSolver::QuickStep);
    EXPECT_EQ(spec->sim.friction, 0.5);
    const Error bad = specError(minimal(R"(, "sim": {"solver": "fast"})"));
    EXPECT_NE(bad.message.find("sim.solver must be \"step\" or \"quickstep\""), std::string::npos) << bad.message;
    EXPECT_EQ(bad.line, 2);
}

// "sim_ranges": every run of the study trains across the same ranges, each
// drawing its physics from its own seed; a bad entry is located at the key.
TEST(Spec, SimRangesReachEveryRun)
{
    const std::string text = minimal(R"(, "sim_ranges": {"friction": [0.5, 1.2], "samples": 2, "aggregate": "worst"})");
    const auto study = Study::fromBytes(QByteArray::fromStdString(text), "t.json", kSourceDir);
    ASSERT_TRUE(study) << testsupport::whyNot(study);
    ASSERT_FALSE(study->runs().empty());
    const OptimizationRequest r = runRequest(*study, study->runs().front());
    ASSERT_TRUE(r.simRanges);
    EXPECT_EQ(r.simRanges->samples, 2);
    EXPECT_EQ(r.simRanges->aggregate, PhysicsRanges::Aggregate::Worst);
    EXPECT_TRUE(r.toJson().contains(QStringLiteral("sim_ranges")));

    const Error bad = specError(minimal(R"(,
 "sim_ranges": {"friction": [1.2, 0.5]})"));
    EXPECT_NE(bad.message.find("sim_ranges: friction: [1.2, 0.5] is reversed"), std::string::npos) << bad.message;
    EXPECT_EQ(bad.line, 3);
}

// A run no optimizer could start is refused when the study loads, naming the
// run, instead of failing after the runs before it have spent their time.
TEST(Plan, ARunThatCannotStartIsRefusedBeforeAnyRuns)
{
    const std::string text = R"({"name": "t", "kind": "comparison", "robots": ["cross", "snake3"], "cpgs": ["sine"],
 "methods": ["cmaes"], "budget": {"iterations": 2}, "settings": {"sharing": ["none", "mirror"]}})";
    const Errors errors = testsupport::errorOf(Study::fromBytes(QByteArray::fromStdString(text), "t.json", kSourceDir));
    ASSERT_FALSE(errors.empty());
    EXPECT_NE(errors.front().message.find("run snake3-sine-cmaes-sharing=mirror-rep01"), std::string::npos)
        << errors.front().message;
    EXPECT_NE(errors.front().message.find("no modules that mirror each other"), std::string::npos)
        << errors.front().message;
}

// A spec kept outside the project still names shipped robots when it is run
// from the project folder.
TEST(Plan, RobotsResolveFromTheCurrentFolder)
{
    QTemporaryDir elsewhere;
    ASSERT_TRUE(elsewhere.isValid());
    const QString previous = QDir::currentPath();
    ASSERT_TRUE(QDir::setCurrent(QString::fromStdString(kSourceDir)));
    const auto found = Study::fromBytes(minimal().c_str(), "t.json", elsewhere.path().toStdString());
    ASSERT_TRUE(QDir::setCurrent(elsewhere.path()));
    const auto notFound = Study::fromBytes(minimal().c_str(), "t.json", elsewhere.path().toStdString());
    QDir::setCurrent(previous);

    ASSERT_TRUE(found) << testsupport::whyNot(found);
    EXPECT_EQ(found->runs().front().robotName, "snake3");
    EXPECT_FALSE(notFound);
    const Errors missing = testsupport::errorOf(notFound);
    ASSERT_FALSE(missing.empty());
    EXPECT_NE(missing.front().message.find("robots/ of the current folder"), std::string::npos);
}

// The shipped specs load and plan the thesis's run counts.
TEST(ShippedSpecs, FullSizeMatchTheThesis)
{
    const std::map<std::string, std::size_t> expected{
        {"thesis-4.3.1-vmax.json", 5 * 6 * 10},
        {"thesis-4.3.1-rmin.json", 5 * 2 * 2 * 11 * 25},
        {"thesis-4.3.2-comparison.json", 50 * 4 * 5 * 2},
        {"thesis-4.3.3-failures-1.json", 3 * 3 * 3 * 25},
        {"thesis-4.3.3-failures-2.json", 3 * 3 * 3 * 25},
        {"comparison-cmaes-hybrid.json", 5 * 2 * 5 * 50},
        {"thesis-4.3.2-snake5-pso-fepso.json", 50 * 2},
    };
    for (const auto &[file, count] : expected) {
        for (const char *folder : {"/experiments/", "/experiments/quick/"}) {
            const auto study = Study::load(kSourceDir + folder + file);
            ASSERT_TRUE(study) << file << ": " << testsupport::whyNot(study);
            if (std::string(folder) == "/experiments/")
                EXPECT_EQ(study->runs().size(), count) << file;
            else
                EXPECT_EQ(study->spec().repeats, 2) << file;
        }
    }
    const auto comparison = Study::load(kSourceDir + "/experiments/thesis-4.3.2-comparison.json");
    ASSERT_TRUE(comparison);
    EXPECT_EQ(comparison->spec().iterations, 200);
    EXPECT_EQ(comparison->spec().seconds, 10.0);
    const auto failures = Study::load(kSourceDir + "/experiments/thesis-4.3.3-failures-2.json");
    ASSERT_TRUE(failures);
    EXPECT_EQ(failures->spec().maxFailed, 2);
    EXPECT_EQ(failures->spec().iterations, 100);
}

// Every spec the project ships loads and plans (the docs' commands run them).
TEST(ShippedSpecs, EverySpecLoads)
{
    QDirIterator it(QString::fromStdString(kSourceDir + "/experiments"), {QStringLiteral("*.json")}, QDir::Files,
                    QDirIterator::Subdirectories);
    int count = 0;
    while (it.hasNext()) {
        const std::string path = it.next().toStdString();
        EXPECT_TRUE(testsupport::succeeded(Study::load(path))) << path;
        ++count;
    }
    EXPECT_GE(count, 20);
}

// The sized variants (experiments/sized/, what docs/results.md ran here) are
// slices of the full studies: every run has the full study's id and seed, so
// the full study computes exactly these runs among its own.
TEST(ShippedSpecs, SizedVariantsAreSlicesOfTheFullStudies)
{
    const std::map<std::string, std::string> fullOf{
        {"thesis-4.3.2-snake4-sine.json", "thesis-4.3.2-comparison.json"},
        {"thesis-4.3.2-nonlinear.json", "thesis-4.3.2-comparison.json"},
        {"comparison-cmaes-hybrid.json", "comparison-cmaes-hybrid.json"},
        {"thesis-4.3.3-failures-1.json", "thesis-4.3.3-failures-1.json"},
    };
    std::set<std::string> shipped;
    for (const QString &f : QDir(QString::fromStdString(kSourceDir + "/experiments/sized")).entryList({"*.json"}))
        shipped.insert(f.toStdString());
    std::set<std::string> mapped;
    for (const auto &[sized, full] : fullOf)
        mapped.insert(sized);
    EXPECT_EQ(shipped, mapped) << "every sized spec names its full study here";

    for (const auto &[sizedFile, fullFile] : fullOf) {
        const auto sized = Study::load(kSourceDir + "/experiments/sized/" + sizedFile);
        ASSERT_TRUE(sized) << sizedFile << ": " << testsupport::whyNot(sized);
        const auto full = Study::load(kSourceDir + "/experiments/" + fullFile);
        ASSERT_TRUE(full) << fullFile;
        EXPECT_LT(sized->runs().size(), full->runs().size()) << sizedFile;
        EXPECT_EQ(sized->spec().seconds, full->spec().seconds) << sizedFile;
        std::map<std::string, std::uint64_t> fullSeeds;
        for (const PlannedRun &run : full->runs())
            fullSeeds[run.id] = run.seed;
        for (const PlannedRun &run : sized->runs()) {
            const auto it = fullSeeds.find(run.id);
            ASSERT_NE(it, fullSeeds.end()) << sizedFile << ": run " << run.id << " is not in " << fullFile;
            EXPECT_EQ(run.seed, it->second) << sizedFile << ": " << run.id;
        }
    }
}

} // namespace
} // namespace loco
