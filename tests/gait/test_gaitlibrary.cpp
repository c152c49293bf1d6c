// SPDX-License-Identifier: GPL-3.0-or-later
// Gait library files: JSON round trip, and each located error (malformed
// JSON, unknown keys, duplicate scenarios, gaits for another robot).
#include "../support/resultsupport.h"
#include "../support/simtestsupport.h"

#include "cpg/cpg.h"
#include "gait/gaitlibrary.h"
#include "textposition.h"

#include <gmock/gmock.h>

#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QTemporaryDir>

using namespace loco;
using loco::test::robot;
using loco::testsupport::errorOf;
using loco::testsupport::whyNot;
using testing::HasSubstr;

namespace {

Gait gaitFor3(double amplitude, const FailureScenario &failures)
{
    Gait gait = gaitFor(robot("snake3"), CpgKind::Sine, {});
    for (const ParameterSpec &spec : cpgParameterSpecs(CpgKind::Sine, 3))
        gait.parameters.push_back(spec.lower + (spec.upper - spec.lower) * amplitude);
    gait.failures = failures;
    gait.fitness = 1.0 / 3.0 + amplitude;
    gait.provenance.method = "cmaes";
    gait.provenance.seed = 12345678901234567890ull;
    gait.provenance.trueEvaluations = 1008;
    return gait;
}

FailureScenario scenario(const char *text)
{
    return *FailureScenario::parse(text, 3);
}

GaitLibrary sampleLibrary()
{
    const Organism snake3 = robot("snake3");
    GaitLibrary library;
    library.organismName = snake3.name();
    library.organismHash = snake3.contentHash();
    library.moduleCount = 3;
    library.entries.push_back({FailureScenario(), gaitFor3(0.2, FailureScenario()), 1.25, 0.75});
    library.entries.push_back({scenario("2:stuck=0"), gaitFor3(0.4, scenario("2:stuck=0")), 0.1 + 0.2, -0.5});
    library.entries.push_back({scenario("3:weak=0.3"), gaitFor3(0.6, scenario("3:weak=0.3")), std::nullopt,
                               std::nullopt});
    library.robust = gaitFor3(0.8, FailureScenario());
    library.provenance.tool = "loco test";
    library.provenance.method = "cmaes";
    library.provenance.seed = 18446744073709551615ull;
    library.provenance.settings = "failures=single modes=stuck=0";
    library.provenance.trueEvaluations = 4242;
    return library;
}

// Where `needle` first appears in `text`, as the error would name it.
std::pair<int, int> placeOf(const std::string &text, const std::string &needle, std::size_t from = 0)
{
    const std::size_t at = text.find(needle, from);
    EXPECT_NE(at, std::string::npos) << needle;
    return lineColumnAt(text, at);
}

void expectAt(const Result<GaitLibrary> &read, std::pair<int, int> place, const std::string &message)
{
    ASSERT_FALSE(read) << "accepted";
    EXPECT_EQ(read.error().file, "lib.json");
    EXPECT_EQ(std::pair(read.error().line, read.error().column), place) << read.error().toString();
    EXPECT_THAT(read.error().message, HasSubstr(message));
}

std::string replaced(std::string text, const std::string &from, const std::string &to)
{
    const std::size_t at = text.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    return at == std::string::npos ? text : text.replace(at, from.size(), to);
}

} // namespace

TEST(GaitLibraryFile, JsonRoundTripsEveryField)
{
    const GaitLibrary library = sampleLibrary();
    const std::string json = gaitLibraryToJson(library);
    const auto back = gaitLibraryFromJson(json, "lib.json");
    ASSERT_TRUE(back) << whyNot(back);
    EXPECT_EQ(back->organismName, "snake3");
    EXPECT_EQ(back->organismHash, library.organismHash);
    EXPECT_EQ(back->moduleCount, 3);
    ASSERT_EQ(back->entries.size(), 3u);
    for (std::size_t i = 0; i < 3; ++i) {
        EXPECT_EQ(back->entries[i].scenario, library.entries[i].scenario);
        EXPECT_EQ(back->entries[i].gait.parameters, library.entries[i].gait.parameters);
        EXPECT_EQ(back->entries[i].gait.fitness, library.entries[i].gait.fitness);
        EXPECT_EQ(back->entries[i].gait.failures, library.entries[i].scenario);
        EXPECT_EQ(back->entries[i].healthyFitness, library.entries[i].healthyFitness);
        EXPECT_EQ(back->entries[i].robustFitness, library.entries[i].robustFitness);
    }
    ASSERT_TRUE(back->robust);
    EXPECT_EQ(back->robust->parameters, library.robust->parameters);
    EXPECT_EQ(back->provenance.seed, library.provenance.seed);
    EXPECT_EQ(back->provenance.settings, library.provenance.settings);
    EXPECT_EQ(back->provenance.trueEvaluations, 4242);
    EXPECT_EQ(gaitLibraryToJson(*back), json); // bit for bit: a resumed build writes the same file
    ASSERT_NE(back->find(scenario("2:stuck=0")), nullptr);
    EXPECT_EQ(back->find(scenario("2:stuck=0"))->healthyFitness, 0.1 + 0.2);
    EXPECT_EQ(back->find(scenario("1:limp")), nullptr);
}

TEST(GaitLibraryFile, WithoutRobustGaitOrScoresStillReads)
{
    GaitLibrary library = sampleLibrary();
    library.robust.reset();
    for (GaitLibraryEntry &e : library.entries)
        e.healthyFitness = e.robustFitness = std::nullopt;
    const auto back = gaitLibraryFromJson(gaitLibraryToJson(library), "lib.json");
    ASSERT_TRUE(back) << whyNot(back);
    EXPECT_FALSE(back->robust);
    EXPECT_FALSE(back->entries[0].healthyFitness);
}

TEST(GaitLibraryFile, MalformedJsonIsLocated)
{
    const std::string text = "{\n  \"format\": \"locostudio-gait-library\",\n  \"version\": 1,\n  oops\n}\n";
    const auto read = gaitLibraryFromJson(text, "lib.json");
    ASSERT_FALSE(read);
    EXPECT_EQ(read.error().file, "lib.json");
    EXPECT_EQ(read.error().line, 4);
    EXPECT_GT(read.error().column, 0);
    EXPECT_THAT(read.error().message, HasSubstr("malformed JSON"));
}

TEST(GaitLibraryFile, NotALibraryOrAnotherVersionIsRefused)
{
    EXPECT_THAT(errorOf(gaitLibraryFromJson("[]", "lib.json")).message, HasSubstr("expected a JSON object"));
    const std::string json = gaitLibraryToJson(sampleLibrary());
    const auto gait = gaitLibraryFromJson(gaitToJson(gaitFor3(0.5, {})), "lib.json");
    EXPECT_THAT(errorOf(gait).message, HasSubstr("\"format\" must be \"locostudio-gait-library\""));
    const std::string v2 = replaced(json, "\"version\": 1", "\"version\": 2");
    // The library's own version: its last key (the gaits inside have theirs).
    expectAt(gaitLibraryFromJson(v2, "lib.json"), placeOf(v2, "\"version\": 2\n}"),
             "unsupported gait library version 2");
}

TEST(GaitLibraryFile, UnknownKeysAreLocated)
{
    const std::string json = gaitLibraryToJson(sampleLibrary());
    const std::string top = replaced(json, "\"robust\": {", "\"robustt\": {");
    expectAt(gaitLibraryFromJson(top, "lib.json"), placeOf(top, "\"robustt\""), "unknown key \"robustt\"");

    // In the second entry: its key's own line, not the first entry's.
    const std::size_t second = json.find("\"healthy_fitness\"", json.find("\"healthy_fitness\"") + 1);
    std::string inEntry = json;
    inEntry.replace(second, std::string("\"healthy_fitness\"").size(), "\"healthy_fitnes\"");
    expectAt(gaitLibraryFromJson(inEntry, "lib.json"), placeOf(inEntry, "\"healthy_fitnes\""),
             "unknown key \"entries[1].healthy_fitnes\"");

    // The library's own organism (indented once inside the top level; the
    // gaits inside have theirs, deeper).
    const std::string inOrganism =
        replaced(json, "\n        \"modules\": 3,\n", "\n        \"modules\": 3, \"colour\": \"red\",\n");
    expectAt(gaitLibraryFromJson(inOrganism, "lib.json"), placeOf(inOrganism, "\"colour\""),
             "unknown key \"organism.colour\"");
}

TEST(GaitLibraryFile, DuplicateScenariosAreLocated)
{
    const std::string json = gaitLibraryToJson(sampleLibrary());
    // The third entry names the second's scenario (written differently: the
    // canonical text decides).
    const std::string twice = replaced(json, "\"scenario\": \"3:weak=0.29999999999999999\"",
                                       "\"scenario\": \"2:stuck=0.0\"");
    expectAt(gaitLibraryFromJson(twice, "lib.json"), placeOf(twice, "\"scenario\": \"2:stuck=0.0\""),
             "entries[2]: scenario \"2:stuck=0\" is already entries[1]'s");
}

TEST(GaitLibraryFile, ScenarioForAModuleTheRobotLacksIsLocated)
{
    const std::string json = gaitLibraryToJson(sampleLibrary());
    const std::string bad = replaced(json, "\"scenario\": \"2:stuck=0\"", "\"scenario\": \"7:limp\"");
    expectAt(gaitLibraryFromJson(bad, "lib.json"), placeOf(bad, "\"scenario\": \"7:limp\""),
             "module 7 does not exist (the robot has 3 modules)");
}

TEST(GaitLibraryFile, GaitsForAnotherRobotAreLocated)
{
    GaitLibrary library = sampleLibrary();
    Gait other = gaitFor(robot("snake4"), CpgKind::Sine, {});
    for (const ParameterSpec &spec : cpgParameterSpecs(CpgKind::Sine, 4))
        other.parameters.push_back(spec.lower);
    library.entries[1].gait = other;
    const std::string json = gaitLibraryToJson(library);
    // The place of entries[1].gait: the second "gait" key of the file.
    const std::size_t firstGait = json.find("\"gait\"");
    expectAt(gaitLibraryFromJson(json, "lib.json"), placeOf(json, "\"gait\"", firstGait + 1),
             "entries[1].gait was made for robot 'snake4' (4 modules");

    library = sampleLibrary();
    library.robust = other;
    const std::string robust = gaitLibraryToJson(library);
    expectAt(gaitLibraryFromJson(robust, "lib.json"), placeOf(robust, "\"robust\""),
             "robust was made for robot 'snake4'");
}

TEST(GaitLibraryFile, BrokenGaitInsideIsLocatedAtItsEntry)
{
    const std::string json = gaitLibraryToJson(sampleLibrary());
    const std::string bad = replaced(json, "\"kind\": \"sine\"", "\"kind\": \"wobble\"");
    const auto read = gaitLibraryFromJson(bad, "lib.json");
    expectAt(read, placeOf(bad, "\"gait\""), "entries[0].gait: cpg.kind must be");
}

TEST(GaitLibraryFile, SavesAtomicallyAndLoadsNamingTheFile)
{
    QTemporaryDir dir;
    ASSERT_TRUE(dir.isValid());
    const std::string path = dir.filePath(QStringLiteral("lib.json")).toStdString();
    ASSERT_TRUE(saveGaitLibraryFile(sampleLibrary(), path));
    const auto loaded = loadGaitLibraryFile(path);
    ASSERT_TRUE(loaded) << whyNot(loaded);
    EXPECT_EQ(gaitLibraryToJson(*loaded), gaitLibraryToJson(sampleLibrary()));

    const std::string missing = dir.filePath(QStringLiteral("none.json")).toStdString();
    EXPECT_EQ(errorOf(loadGaitLibraryFile(missing)).file, missing);
    QFile broken(dir.filePath(QStringLiteral("broken.json")));
    ASSERT_TRUE(broken.open(QIODevice::WriteOnly));
    broken.write("{\"format\": \"locostudio-gait-library\",\n\"version\": 1,\n\"extra\": true}");
    broken.close();
    const auto read = loadGaitLibraryFile(broken.fileName().toStdString());
    EXPECT_EQ(errorOf(read).file, broken.fileName().toStdString());
    EXPECT_EQ(errorOf(read).line, 3);
    EXPECT_THAT(errorOf(read).message, HasSubstr("unknown key \"extra\""));
}

// The schema in docs/ lists exactly the keys a library has at each level
// (a full library writes every key the reader takes; the reader refuses
// any other).
TEST(GaitLibraryFile, TheSchemaListsEveryKey)
{
    QFile file(QStringLiteral(LOCO_SOURCE_DIR "/docs/gait-library.schema.json"));
    ASSERT_TRUE(file.open(QIODevice::ReadOnly));
    const QJsonObject schema = QJsonDocument::fromJson(file.readAll()).object().value(QStringLiteral("properties")).toObject();
    const QJsonObject written =
        QJsonDocument::fromJson(QByteArray::fromStdString(gaitLibraryToJson(sampleLibrary()))).object();
    auto keysOf = [](const QJsonObject &o) {
        QStringList keys = o.keys();
        keys.sort();
        return keys;
    };
    auto propertiesOf = [](const QJsonValue &v) { return v.toObject().value(QStringLiteral("properties")).toObject(); };
    EXPECT_EQ(keysOf(schema), keysOf(written));
    for (const char *key : {"organism", "provenance"})
        EXPECT_EQ(keysOf(propertiesOf(schema.value(QLatin1String(key)))),
                  keysOf(written.value(QLatin1String(key)).toObject()))
            << key;
    EXPECT_EQ(keysOf(propertiesOf(schema.value(QStringLiteral("entries")).toObject().value(QStringLiteral("items")))),
              keysOf(written.value(QStringLiteral("entries")).toArray().at(0).toObject()));
}
