// SPDX-License-Identifier: GPL-3.0-or-later
#include "cpg/cpg.h"
#include "cpg/travellingwave.h"
#include "export/cfirmwarewriter.h"
#include "gait/gait.h"

#include "exportsupport.h"

#include <QTemporaryDir>

#include <cmath>
#include <cstdio>
#include <numbers>
#include <random>
#include <sstream>
#include <vector>

namespace loco {
namespace {

// A whole gait run: 10 s of the gait at its dt, as the simulator runs it.
constexpr double kRunSeconds = 10.0;
constexpr double kTolerance = 1e-9;

QString compiler()
{
    return QStandardPaths::findExecutable(QStringLiteral("gcc"));
}

// Parameters drawn inside the thesis's bounds, so coupling terms are busy.
std::vector<double> randomParameters(CpgKind kind, int modules, unsigned seed)
{
    std::mt19937_64 rng(seed);
    std::vector<double> p;
    for (const ParameterSpec &spec : cpgParameterSpecs(kind, modules))
        p.push_back(std::uniform_real_distribution<double>(spec.lower, spec.upper)(rng));
    return p;
}

// Rows of "t u1 .. um" from core/cpg, feeding the commanded angles back as
// measured ones, exactly as the exported main() does.
std::vector<std::vector<double>> coreRun(const Gait &gait)
{
    auto cpg = makeCpg(gait.kind, gait.moduleCount, gait.parameters);
    EXPECT_TRUE(cpg);
    std::vector<std::vector<double>> rows;
    if (!cpg)
        return rows;
    const long steps = std::lround(kRunSeconds / gait.config.dt);
    std::vector<double> measured;
    for (long n = 0;; ++n) {
        std::vector<double> row{cpg->time()};
        row.insert(row.end(), cpg->targets().begin(), cpg->targets().end());
        rows.push_back(row);
        if (n == steps)
            break;
        measured.assign(cpg->targets().begin(), cpg->targets().end());
        cpg->step(gait.config.dt, measured);
    }
    return rows;
}

struct Exported
{
    std::string source;
    std::vector<std::vector<double>> rows;
};

// Exports, compiles with the strictest flags the firmware promises, runs.
Exported compileAndRun(const Gait &gait, const QTemporaryDir &dir, const QStringList &extraFlags = {})
{
    Exported result;
    const auto source = gaitToC(gait, "test-gait.json");
    EXPECT_TRUE(source) << source.error().toString();
    if (!source)
        return result;
    result.source = *source;
    const QString file = dir.filePath(QStringLiteral("gait.c"));
    const QString program = dir.filePath(QStringLiteral("gait"));
    EXPECT_TRUE(exporttest::writeFile(file, *source));
    QStringList flags{QStringLiteral("-std=c99"), QStringLiteral("-Wall"), QStringLiteral("-Wextra"),
                      QStringLiteral("-Werror"), QStringLiteral("-pedantic"), QStringLiteral("-O2"),
                      QStringLiteral("-DLOCO_GAIT_MAIN")};
    flags << extraFlags << file << QStringLiteral("-o") << program << QStringLiteral("-lm");
    const exporttest::Run build = exporttest::run(compiler(), flags);
    EXPECT_EQ(build.exitCode, 0) << build.err.toStdString();
    if (build.exitCode != 0)
        return result;
    const exporttest::Run run = exporttest::run(program, {});
    EXPECT_EQ(run.exitCode, 0) << run.err.toStdString();
    std::istringstream lines(run.out.toStdString());
    for (std::string line; std::getline(lines, line);) {
        std::istringstream fields(line);
        std::vector<double> row;
        for (double v; fields >> v;)
            row.push_back(v);
        result.rows.push_back(row);
    }
    return result;
}

void expectSameRun(const Gait &gait, const QStringList &extraFlags = {})
{
    ASSERT_FALSE(compiler().isEmpty()) << "the C firmware test needs gcc";
    QTemporaryDir dir;
    ASSERT_TRUE(dir.isValid());
    const Exported exported = compileAndRun(gait, dir, extraFlags);
    const auto expected = coreRun(gait);
    ASSERT_EQ(exported.rows.size(), expected.size());
    ASSERT_EQ(expected.size(), static_cast<std::size_t>(std::lround(kRunSeconds / gait.config.dt)) + 1);
    double worst = 0;
    for (std::size_t n = 0; n < expected.size(); ++n) {
        ASSERT_EQ(exported.rows[n].size(), static_cast<std::size_t>(gait.moduleCount) + 1) << "row " << n;
        for (std::size_t i = 0; i < expected[n].size(); ++i) {
            const double diff = std::abs(exported.rows[n][i] - expected[n][i]);
            worst = std::max(worst, diff);
            ASSERT_LE(diff, kTolerance) << "row " << n << " column " << i;
        }
    }
    ::testing::Test::RecordProperty("worst_difference", std::to_string(worst));
    std::printf("worst difference C vs core: %.3g over %zu rows\n", worst, expected.size());
    // Targets move: a constant output would match trivially.
    double spread = 0;
    for (const auto &row : expected)
        spread = std::max(spread, std::abs(row[1] - expected.front()[1]));
    EXPECT_GT(spread, 0.01);
}

Organism snake5()
{
    return exporttest::robot(exporttest::kSourceDir + QStringLiteral("/robots/snake5.grid"));
}

TEST(CFirmware, SineWaveMatchesCoreCpgOverAWholeRun)
{
    const Organism organism = snake5();
    expectSameRun(gaitFor(organism, CpgKind::Sine, travellingWave(5, -3, std::numbers::pi / 5, 0.2)));
}

TEST(CFirmware, RandomSineMatchesCoreCpgAtAnotherDt)
{
    const Organism organism = exporttest::robot(exporttest::kSourceDir + QStringLiteral("/robots/cross.grid"));
    Gait gait = gaitFor(organism, CpgKind::Sine, randomParameters(CpgKind::Sine, 5, 7));
    gait.config.dt = 0.005;
    expectSameRun(gait);
}

TEST(CFirmware, NonlinearMatchesCoreCpgOverAWholeRun)
{
    const Organism organism = snake5();
    expectSameRun(gaitFor(organism, CpgKind::Nonlinear, randomParameters(CpgKind::Nonlinear, 5, 11)));
}

TEST(CFirmware, NonlinearSixteenModulesMatchesCoreCpg)
{
    const Organism organism = exporttest::robot(exporttest::kSourceDir + QStringLiteral("/robots/quadruped.grid"));
    expectSameRun(gaitFor(organism, CpgKind::Nonlinear, randomParameters(CpgKind::Nonlinear, 16, 13)));
}

TEST(CFirmware, TwoSidedNonlinearMatchesCoreCpgOverAWholeRun)
{
    const Organism organism = snake5();
    expectSameRun(gaitFor(organism, CpgKind::NonlinearTwoSided, randomParameters(CpgKind::NonlinearTwoSided, 5, 23)));
}

TEST(CFirmware, FeedbackNonlinearMatchesCoreCpgWithTheSameMeasuredAngles)
{
    const Organism organism = snake5();
    Gait gait = gaitFor(organism, CpgKind::FbNonlinear, randomParameters(CpgKind::FbNonlinear, 5, 17));
    gait.config.dt = 0.005;
    expectSameRun(gait);
}

TEST(CFirmware, UnoptimizedBuildMatchesToo)
{
    const Organism organism = snake5();
    expectSameRun(gaitFor(organism, CpgKind::Nonlinear, randomParameters(CpgKind::Nonlinear, 5, 19)),
                  {QStringLiteral("-O0")});
}

// The firmware part on its own: no main, no stdio, only the three headers.
TEST(CFirmware, IsSelfContainedC99)
{
    ASSERT_FALSE(compiler().isEmpty()) << "the C firmware test needs gcc";
    QTemporaryDir dir;
    ASSERT_TRUE(dir.isValid());
    for (CpgKind kind : kCpgKinds) {
        SCOPED_TRACE(std::string(cpgKindName(kind)));
        Gait gait = gaitFor(snake5(), kind, randomParameters(kind, 5, 23));
        gait.provenance.method = "a method */ with /* comment ?? characters";
        const auto source = gaitToC(gait, "weird */ name.json");
        ASSERT_TRUE(source) << source.error().toString();
        std::istringstream lines(*source);
        std::vector<std::string> includes;
        bool inMain = false;
        for (std::string line; std::getline(lines, line);) {
            if (line.starts_with("#ifdef LOCO_GAIT_MAIN"))
                inMain = true;
            if (line.starts_with("#endif"))
                inMain = false;
            if (!inMain && line.starts_with("#include"))
                includes.push_back(line);
        }
        EXPECT_EQ(includes, (std::vector<std::string>{"#include <math.h>", "#include <stddef.h>", "#include <stdint.h>"}));
        EXPECT_NE(source->find(gait.organismHash), std::string::npos);
        EXPECT_NE(source->find(std::string("loco ") + LOCO_VERSION), std::string::npos);
        EXPECT_NE(source->find(std::string("CPG: ") + std::string(cpgKindName(kind))), std::string::npos);

        const QString file = dir.filePath(QStringLiteral("gait.c"));
        ASSERT_TRUE(exporttest::writeFile(file, *source));
        const exporttest::Run build = exporttest::run(
            compiler(), {QStringLiteral("-std=c99"), QStringLiteral("-Wall"), QStringLiteral("-Wextra"),
                         QStringLiteral("-Werror"), QStringLiteral("-pedantic"), QStringLiteral("-c"), file,
                         QStringLiteral("-o"), dir.filePath(QStringLiteral("gait.o"))});
        EXPECT_EQ(build.exitCode, 0) << build.err.toStdString();
    }
}

// Firmware code of its own, linked against the exported file as a user's
// would be: the API as documented, and fb-nonlinear's NULL measured angles
// mean the targets before the step.
TEST(CFirmware, ApiWorksFromAnotherTranslationUnit)
{
    ASSERT_FALSE(compiler().isEmpty()) << "the C firmware test needs gcc";
    QTemporaryDir dir;
    ASSERT_TRUE(dir.isValid());
    Gait gait = gaitFor(snake5(), CpgKind::FbNonlinear, randomParameters(CpgKind::FbNonlinear, 5, 29));
    const auto source = gaitToC(gait, "fb.json");
    ASSERT_TRUE(source) << source.error().toString();
    // The declarations a firmware project would put in its header.
    const std::string driver = R"(#include <stddef.h>
#include <stdio.h>
typedef struct loco_gait_state {
    double time;
    double state[15], k1[15], k2[15], k3[15], k4[15], scratch[15];
    double phase_velocity[5], held[5];
} loco_gait_state;
void loco_gait_init(loco_gait_state *s, double *out_targets);
void loco_gait_step(loco_gait_state *s, double dt, const double *measured, double *out_targets);
void loco_gait_targets(const loco_gait_state *s, double *out_targets);
size_t loco_gait_module_count(void);

int main(void)
{
    loco_gait_state a, b;
    double ta[5], tb[5], measured[5], again[5];
    size_t i;
    long n;
    if (loco_gait_module_count() != 5)
        return 2;
    loco_gait_init(&a, ta);
    loco_gait_init(&b, NULL);
    loco_gait_targets(&b, tb);
    for (n = 0; n < 1000; ++n) {
        for (i = 0; i < 5; ++i)
            measured[i] = ta[i];
        loco_gait_step(&a, 0.01, measured, ta);
        loco_gait_step(&b, 0.01, NULL, tb);
        loco_gait_targets(&a, again);
        for (i = 0; i < 5; ++i)
            if (ta[i] != tb[i] || again[i] != ta[i])
                return 3;
    }
    loco_gait_step(&a, 0.01, measured, NULL);
    printf("%.17g\n", a.time);
    return 0;
}
)";
    const QString gaitFile = dir.filePath(QStringLiteral("gait.c"));
    const QString driverFile = dir.filePath(QStringLiteral("driver.c"));
    ASSERT_TRUE(exporttest::writeFile(gaitFile, *source));
    ASSERT_TRUE(exporttest::writeFile(driverFile, driver));
    const QString program = dir.filePath(QStringLiteral("driver"));
    const exporttest::Run build = exporttest::run(
        compiler(), {QStringLiteral("-std=c99"), QStringLiteral("-Wall"), QStringLiteral("-Wextra"),
                     QStringLiteral("-Werror"), QStringLiteral("-pedantic"), QStringLiteral("-O2"), driverFile, gaitFile,
                     QStringLiteral("-o"), program, QStringLiteral("-lm")});
    ASSERT_EQ(build.exitCode, 0) << build.err.toStdString();
    const exporttest::Run run = exporttest::run(program, {});
    EXPECT_EQ(run.exitCode, 0) << "2: module count, 3: NULL measured angles differ from the commanded ones";
    EXPECT_NEAR(run.out.trimmed().toDouble(), 10.01, 1e-9);
}

TEST(CFirmware, RefusesAGaitThatDoesNotFitItsKind)
{
    Gait gait = gaitFor(snake5(), CpgKind::Nonlinear, std::vector<double>(15, 0.1));
    const auto unfit = gaitToC(gait, "g.json");
    ASSERT_FALSE(unfit);
    EXPECT_NE(unfit.error().message.find("needs 55"), std::string::npos) << unfit.error().message;
    gait = gaitFor(snake5(), CpgKind::Sine, std::vector<double>(15, std::nan("")));
    EXPECT_FALSE(gaitToC(gait, "g.json"));
}

} // namespace
} // namespace loco
