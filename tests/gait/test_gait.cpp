// SPDX-License-Identifier: GPL-3.0-or-later
// Gait files: JSON round trip, located errors, the robot check.
#include "../support/resultsupport.h"
#include "../support/simtestsupport.h"

#include "cpg/cpg.h"
#include "gait/gait.h"

#include <gmock/gmock.h>

#include <QJsonDocument>
#include <QJsonObject>
#include <QTemporaryDir>

using namespace loco;
using loco::testsupport::succeeded;
using loco::test::robot;
using loco::testsupport::errorOf;
using loco::testsupport::whyNot;

namespace {

Gait sampleGait()
{
    Gait gait = gaitFor(robot("cross"), CpgKind::Nonlinear, {});
    for (const ParameterSpec &spec : cpgParameterSpecs(CpgKind::Nonlinear, 5))
        gait.parameters.push_back(spec.lower + (spec.upper - spec.lower) / 3.0);
    gait.task = Task::RotateLeft;
    gait.weights = {1.5, 0.5};
    gait.duration = 7.5;
    gait.config.friction = 0.7;
    gait.config.dt = 0.005;
    gait.failures = *FailureScenario::parse("3:stuck=0.1,5:weak=0.5", 5);
    gait.fitness = 0.123456789012345678;
    gait.provenance.method = "pso";
    gait.provenance.seed = 18446744073709551615ull;
    gait.provenance.settings = "swarm=20";
    gait.provenance.trueEvaluations = 1234567;
    TrainingRecord training;
    training.failures = "all:1";
    training.aggregate = "mean";
    training.scenarios = {FailureScenario(), *FailureScenario::parse("2:stuck=0", 5)};
    gait.training = training;
    return gait;
}

} // namespace

TEST(GaitFile, JsonRoundTripsEveryField)
{
    const Gait gait = sampleGait();
    const auto back = gaitFromJson(gaitToJson(gait), "g.json");
    ASSERT_TRUE(back) << whyNot(back);
    EXPECT_EQ(back->kind, gait.kind);
    EXPECT_EQ(back->parameters, gait.parameters);
    EXPECT_EQ(back->organismName, "cross");
    EXPECT_EQ(back->organismHash, robot("cross").contentHash());
    EXPECT_EQ(back->task, Task::RotateLeft);
    EXPECT_EQ(back->weights, gait.weights);
    EXPECT_EQ(back->duration, 7.5);
    EXPECT_EQ(back->config, gait.config);
    EXPECT_EQ(back->failures, gait.failures);
    EXPECT_EQ(back->fitness, gait.fitness);
    EXPECT_EQ(back->provenance.seed, gait.provenance.seed);
    EXPECT_EQ(back->provenance.settings, "swarm=20");
    EXPECT_EQ(back->provenance.trueEvaluations, 1234567);
    ASSERT_TRUE(back->training);
    EXPECT_EQ(*back->training, *gait.training);
    EXPECT_EQ(gaitToJson(*back), gaitToJson(gait));
}

TEST(GaitFile, TrainingAndBudgetAreOptionalAndChecked)
{
    // A gait trained on the healthy robot writes no training member and
    // reads back without one.
    Gait healthy = sampleGait();
    healthy.training.reset();
    healthy.provenance.trueEvaluations.reset();
    const std::string json = gaitToJson(healthy);
    EXPECT_EQ(json.find("\"training\""), std::string::npos);
    EXPECT_EQ(json.find("true_evaluations"), std::string::npos);
    const auto back = gaitFromJson(json, "g.json");
    ASSERT_TRUE(back) << back.error().toString();
    EXPECT_FALSE(back->training);
    EXPECT_FALSE(back->provenance.trueEvaluations);

    auto edited = [](std::string text, const std::string &from, const std::string &to) {
        text.replace(text.find(from), from.size(), to);
        return text;
    };
    // Why a gait file is refused ("" when it is read).
    auto refusal = [](const std::string &json) {
        const auto read = gaitFromJson(json, "g.json");
        return read ? std::string() : read.error().message;
    };
    const std::string trained = gaitToJson(sampleGait());
    EXPECT_THAT(refusal(edited(trained, "\"2:stuck=0\"", "\"9:stuck=0\"")), testing::HasSubstr("training.scenarios[1]"));
    EXPECT_THAT(refusal(edited(trained, "\"mean\"", "\"median\"")), testing::HasSubstr("training.aggregate"));
    EXPECT_THAT(refusal(edited(trained, "\"true_evaluations\": 1234567", "\"true_evaluations\": -3")), testing::HasSubstr("provenance.true_evaluations"));
}

TEST(GaitFile, TrueEvaluationsOfOlderGaitsComeFromTheirSettingsText)
{
    Gait gait = sampleGait();
    EXPECT_EQ(trueEvaluationsOf(gait), 1234567);
    gait.provenance.trueEvaluations.reset();
    gait.provenance.settings = "method=pso swarm=20 iterations=30 true_evaluations=600 (fitness is the sum)";
    EXPECT_EQ(trueEvaluationsOf(gait), 600);
    gait.provenance.settings = "method=pso not_true_evaluations=5";
    EXPECT_FALSE(trueEvaluationsOf(gait));
    gait.provenance.settings.clear();
    EXPECT_FALSE(trueEvaluationsOf(gait)); // a hand-set gait spent no budget
}

TEST(GaitFile, FormatOneGaitsLoadWithTheirFitnessInMetres)
{
    // A gait written before fitness counted module lengths: version 1, no unit key.
    QJsonObject old = QJsonDocument::fromJson(QByteArray::fromStdString(gaitToJson(sampleGait()))).object();
    old.insert(QStringLiteral("version"), 1);
    old.remove(QStringLiteral("fitness_unit"));
    const std::string json = QJsonDocument(old).toJson().toStdString();
    const auto back = gaitFromJson(json, "old.json");
    ASSERT_TRUE(back) << whyNot(back);
    EXPECT_EQ(back->fitnessUnit, FitnessUnit::Metres);
    EXPECT_EQ(back->fitness, sampleGait().fitness);
    const auto note = fitnessUnitNote(*back, "old.json");
    ASSERT_TRUE(note);
    EXPECT_EQ(note->rfind("old.json: a format 1 gait", 0), 0u) << *note;
    EXPECT_NE(note->find("metres"), std::string::npos) << *note;
    // Saved again it stays marked as metres; this version's gaits carry no note.
    const auto again = gaitFromJson(gaitToJson(*back), "again.json");
    ASSERT_TRUE(again) << whyNot(again);
    EXPECT_EQ(again->fitnessUnit, FitnessUnit::Metres);
    EXPECT_EQ(sampleGait().fitnessUnit, FitnessUnit::ModuleLengths);
    EXPECT_FALSE(fitnessUnitNote(sampleGait(), "new.json"));
    EXPECT_NE(gaitToJson(sampleGait()).find("\"fitness_unit\": \"module-lengths\""), std::string::npos);
}

TEST(GaitFile, RefusesAnUnknownFitnessUnitAndNewerFormats)
{
    QJsonObject o = QJsonDocument::fromJson(QByteArray::fromStdString(gaitToJson(sampleGait()))).object();
    o.insert(QStringLiteral("fitness_unit"), QStringLiteral("feet"));
    EXPECT_EQ(errorOf(gaitFromJson(QJsonDocument(o).toJson().toStdString(), "g.json")).message,
              "fitness_unit must be \"module-lengths\" or \"metres\"");
    o.insert(QStringLiteral("version"), 3);
    EXPECT_EQ(errorOf(gaitFromJson(QJsonDocument(o).toJson().toStdString(), "g.json")).message,
              "unsupported gait format version 3 (this version reads 1 to 2)");
}

TEST(GaitFile, RefusesMoreModulesThanARobotCanHave)
{
    // A fuzzer found that a huge "modules" asked for gigabytes of parameter
    // names before the parameters were counted.
    QJsonObject o = QJsonDocument::fromJson(QByteArray::fromStdString(gaitToJson(sampleGait()))).object();
    QJsonObject organism = o.value(QStringLiteral("organism")).toObject();
    organism.insert(QStringLiteral("modules"), 2000000000);
    o.insert(QStringLiteral("organism"), organism);
    QJsonObject cpg = o.value(QStringLiteral("cpg")).toObject();
    cpg.insert(QStringLiteral("kind"), QStringLiteral("fb-nonlinear"));
    o.insert(QStringLiteral("cpg"), cpg);
    const auto refused = gaitFromJson(QJsonDocument(o).toJson().toStdString(), "g.json");
    ASSERT_FALSE(refused);
    EXPECT_EQ(refused.error().message, "\"organism\".\"modules\" is 2000000000; a robot has at most 64 modules");
}

TEST(GaitFile, SaveAndLoad)
{
    QTemporaryDir dir;
    const std::string path = dir.filePath(QStringLiteral("g.json")).toStdString();
    ASSERT_TRUE(saveGaitFile(sampleGait(), path));
    const auto loaded = loadGaitFile(path);
    ASSERT_TRUE(loaded) << whyNot(loaded);
    EXPECT_EQ(loaded->parameters, sampleGait().parameters);
}

TEST(GaitFile, MalformedJsonNamesLineAndColumn)
{
    std::string json = gaitToJson(sampleGait());
    const std::size_t at = json.find("\"task\"");
    json.insert(at, "oops ");
    const Error error = errorOf(gaitFromJson(json, "broken.json"));
    int line = 1;
    for (std::size_t i = 0; i < at; ++i)
        line += json[i] == '\n' ? 1 : 0;
    EXPECT_EQ(error.file, "broken.json");
    EXPECT_EQ(error.line, line);
    EXPECT_GT(error.column, 0);
    EXPECT_EQ(error.message.rfind("malformed JSON: ", 0), 0u) << error.message;
}

TEST(GaitFile, RefusesWrongContent)
{
    EXPECT_EQ(errorOf(gaitFromJson("[1, 2]", "a.json")).message, "expected a JSON object (a LocoStudio gait)");
    EXPECT_EQ(errorOf(gaitFromJson("{\"format\": \"other\"}", "a.json")).message,
              "not a LocoStudio gait: \"format\" must be \"locostudio-gait\"");

    std::string json = gaitToJson(sampleGait());
    const std::string missing = "\"f2\"";
    json.replace(json.find(missing), missing.size(), "\"g2\"");
    EXPECT_EQ(errorOf(gaitFromJson(json, "a.json")).message, "cpg.parameters.f2 is missing or not a number");
}

TEST(GaitFile, GaitForAnotherRobotIsRefusedNamingBoth)
{
    const Gait gait = sampleGait();
    EXPECT_TRUE(checkGaitMatches(gait, robot("cross"), "g.json"));
    const auto matches = checkGaitMatches(gait, robot("s-shape"), "g.json");
    ASSERT_FALSE(matches);
    EXPECT_EQ(matches.error().file, "g.json");
    EXPECT_NE(matches.error().message.find("'cross'"), std::string::npos) << matches.error().message;
    EXPECT_NE(matches.error().message.find("'s-shape'"), std::string::npos) << matches.error().message;
}

// One rule for "fits": the CLI, the robot and the studio all ask
// gaitFitsOrganism. The hash must name the organism and the parameter
// count must be the CPG's for its module count; an empty hash fits nothing.
TEST(GaitFile, FitsOnlyItsOwnOrganismWithItsOwnParameterCount)
{
    const Organism cross = robot("cross");
    Gait gait = sampleGait();
    EXPECT_TRUE(gaitFitsOrganism(gait, cross));
    EXPECT_FALSE(gaitFitsOrganism(gait, robot("s-shape")));

    Gait noHash = gait;
    noHash.organismHash.clear();
    EXPECT_FALSE(gaitFitsOrganism(noHash, cross));
    const auto unnamed = checkGaitMatches(noHash, cross, "g.json");
    ASSERT_FALSE(unnamed);
    EXPECT_NE(unnamed.error().message.find("no organism hash"), std::string::npos) << unnamed.error().message;

    Gait shortOne = gait;
    shortOne.parameters.pop_back();
    EXPECT_FALSE(gaitFitsOrganism(shortOne, cross));
    const auto counted = checkGaitMatches(shortOne, cross, "g.json");
    ASSERT_FALSE(counted);
    EXPECT_NE(counted.error().message.find("parameters"), std::string::npos) << counted.error().message;
}
