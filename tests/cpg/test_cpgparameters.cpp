// SPDX-License-Identifier: GPL-3.0-or-later
// CPG kinds, their parameter layouts and bounds, and building a CPG from parameters.
#include "cpgtestsupport.h"

#include "cpg/parameterlayout.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <set>
#include <string>
#include <vector>

namespace loco {
namespace {

using namespace loco::cpgtest;

// ---------------------------------------------------------------- kind names

TEST(CpgKindName, RoundTripsEveryKind)
{
    EXPECT_EQ(cpgKindName(CpgKind::Sine), "sine");
    EXPECT_EQ(cpgKindName(CpgKind::Nonlinear), "nonlinear");
    EXPECT_EQ(cpgKindName(CpgKind::FbNonlinear), "fb-nonlinear");
    EXPECT_EQ(cpgKindName(CpgKind::NonlinearTwoSided), "nonlinear-2s");
    EXPECT_EQ(cpgKindChoices(), "sine, nonlinear, fb-nonlinear or nonlinear-2s");
    for (CpgKind kind : kAllKinds)
        EXPECT_EQ(cpgKindFromName(cpgKindName(kind)), kind);
}

TEST(CpgKindName, RejectsUnknownAndWrongCase)
{
    for (const char *name : {"", "Sine", "SINE", "nonlinear ", " sine", "fb_nonlinear",
                             "fbnonlinear", "FB-nonlinear", "sin"})
        EXPECT_EQ(cpgKindFromName(name), std::nullopt) << '"' << name << '"';
}

// ---------------------------------------------------------------- parameter layout

TEST(CpgParameterSpecs, CountsMatchThesisFormulas)
{
    for (int m = 1; m <= 6; ++m) {
        EXPECT_EQ(cpgParameterSpecs(CpgKind::Sine, m).size(), std::size_t(3 * m));
        EXPECT_EQ(cpgParameterSpecs(CpgKind::Nonlinear, m).size(), std::size_t(2 * m * m + m));
        EXPECT_EQ(cpgParameterSpecs(CpgKind::FbNonlinear, m).size(), std::size_t(m * m + 2 * m));
        // The CLI reports organism/parametercounts.h: both must agree.
        const ParameterCounts counts = parameterCounts(m);
        EXPECT_EQ(cpgParameterCount(CpgKind::Sine, m), std::size_t(counts.sine));
        EXPECT_EQ(cpgParameterCount(CpgKind::Nonlinear, m), std::size_t(counts.nonlinear));
        EXPECT_EQ(cpgParameterCount(CpgKind::FbNonlinear, m), std::size_t(counts.fbNonlinear));
        for (CpgKind kind : kAllKinds)
            EXPECT_EQ(cpgParameterCount(kind, m), cpgParameterSpecs(kind, m).size());
    }
}

// Frequencies in Hz, angles and phases in radians, coupling weights without
// a unit: what the studio writes next to each parameter.
TEST(CpgParameterSpecs, EveryParameterHasItsUnit)
{
    for (CpgKind kind : kAllKinds)
        for (const ParameterSpec &s : cpgParameterSpecs(kind, 3)) {
            const char first = s.name.front();
            const std::string expected = first == 'f' ? "Hz" : first == 'w' ? "" : "rad";
            EXPECT_EQ(s.unit, expected) << s.name;
        }
}

TEST(CpgParameterSpecs, EmptyForNoModules)
{
    for (CpgKind kind : kAllKinds) {
        EXPECT_TRUE(cpgParameterSpecs(kind, 0).empty());
        EXPECT_TRUE(cpgParameterSpecs(kind, -3).empty());
        EXPECT_EQ(cpgParameterCount(kind, 0), 0u);
    }
}

TEST(CpgParameterSpecs, CountDoesNotOverflowForLargeModuleCounts)
{
    // 2m^2+m exceeds INT_MAX at m = 40000.
    EXPECT_EQ(cpgParameterCount(CpgKind::Nonlinear, 40000), std::size_t(3200040000ULL));
}

TEST(CpgParameterSpecs, NamesAreUniqueAndBoxesNonEmpty)
{
    for (CpgKind kind : kAllKinds) {
        std::set<std::string> names;
        for (const ParameterSpec &spec : cpgParameterSpecs(kind, 5)) {
            EXPECT_TRUE(names.insert(spec.name).second) << spec.name;
            EXPECT_LT(spec.lower, spec.upper) << spec.name;
        }
    }
}

TEST(CpgParameterSpecs, SineLayoutIsModuleMajor)
{
    const std::vector<ParameterSpec> specs = cpgParameterSpecs(CpgKind::Sine, 3);
    const char *expected[] = {"f1", "A1", "phi1", "f2", "A2", "phi2", "f3", "A3", "phi3"};
    ASSERT_EQ(specs.size(), std::size(expected));
    for (std::size_t k = 0; k < specs.size(); ++k)
        EXPECT_EQ(specs[k].name, expected[k]) << k;
    EXPECT_DOUBLE_EQ(specs[3].lower, 0.0);
    EXPECT_DOUBLE_EQ(specs[3].upper, 0.2);
    EXPECT_DOUBLE_EQ(specs[4].lower, 0.0);
    EXPECT_DOUBLE_EQ(specs[4].upper, kPi / 5);
    EXPECT_DOUBLE_EQ(specs[8].lower, 0.0);
    EXPECT_DOUBLE_EQ(specs[8].upper, kTwoPi);
}

TEST(CpgParameterSpecs, NonlinearLayoutIsModulesThenWeightsThenBiases)
{
    const std::vector<ParameterSpec> specs = cpgParameterSpecs(CpgKind::Nonlinear, 3);
    const char *expected[] = {"f1", "R1", "theta0_1", "f2", "R2", "theta0_2", "f3", "R3", "theta0_3",
                              "w1_2", "w1_3", "w2_1", "w2_3", "w3_1", "w3_2",
                              "phi1_2", "phi1_3", "phi2_1", "phi2_3", "phi3_1", "phi3_2"};
    ASSERT_EQ(specs.size(), std::size(expected));
    for (std::size_t k = 0; k < specs.size(); ++k)
        EXPECT_EQ(specs[k].name, expected[k]) << k;
    EXPECT_DOUBLE_EQ(specs[0].upper, 0.15);
    EXPECT_DOUBLE_EQ(specs[1].upper, kPi / 5);
    EXPECT_DOUBLE_EQ(specs[2].lower, 0.0);
    EXPECT_DOUBLE_EQ(specs[2].upper, kTwoPi);
    EXPECT_DOUBLE_EQ(specs[9].lower, -1.0);
    EXPECT_DOUBLE_EQ(specs[9].upper, 1.0);
    EXPECT_DOUBLE_EQ(specs[20].lower, 0.0);
    EXPECT_DOUBLE_EQ(specs[20].upper, kTwoPi);
}

TEST(CpgParameterSpecs, FbLayoutHasWeightsButNoBiases)
{
    const std::vector<ParameterSpec> specs = cpgParameterSpecs(CpgKind::FbNonlinear, 3);
    const char *expected[] = {"f1", "R1", "theta0_1", "f2", "R2", "theta0_2", "f3", "R3", "theta0_3",
                              "w1_2", "w1_3", "w2_1", "w2_3", "w3_1", "w3_2"};
    ASSERT_EQ(specs.size(), std::size(expected));
    for (std::size_t k = 0; k < specs.size(); ++k)
        EXPECT_EQ(specs[k].name, expected[k]) << k;
    EXPECT_DOUBLE_EQ(specs[6].upper, 0.15);
    EXPECT_DOUBLE_EQ(specs[14].lower, -1.0);
    EXPECT_DOUBLE_EQ(specs[14].upper, 1.0);
    EXPECT_EQ(cpgParameterSpecs(CpgKind::FbNonlinear, 1).back().name, "theta0_1");
}

// Every index the layout gives (what the CPGs, optimizers, exports and the
// robot emulator read) holds the parameter of that name, for every kind.
TEST(ParameterLayout, EverySlotHoldsTheParameterItNames)
{
    for (CpgKind kind : kAllKinds) {
        for (std::size_t m = 1; m <= 6; ++m) {
            const ParameterLayout layout(kind, m);
            const std::vector<ParameterSpec> specs = cpgParameterSpecs(kind, static_cast<int>(m));
            ASSERT_EQ(layout.size(), specs.size());
            const bool sine = kind == CpgKind::Sine;
            const auto id = [](std::size_t i) { return std::to_string(i + 1); };
            std::set<std::size_t> used;
            for (std::size_t i = 0; i < m; ++i) {
                EXPECT_EQ(specs[layout.frequency(i)].name, "f" + id(i));
                EXPECT_EQ(specs[layout.amplitude(i)].name, (sine ? "A" : "R") + id(i));
                EXPECT_EQ(specs[layout.phase(i)].name, (sine ? "phi" : "theta0_") + id(i));
                used.insert({layout.frequency(i), layout.amplitude(i), layout.phase(i)});
                for (std::size_t j = 0; j < m; ++j) {
                    if (j == i)
                        continue;
                    if (layout.hasWeights()) {
                        EXPECT_EQ(specs[layout.weight(i, j)].name, "w" + id(i) + "_" + id(j));
                        used.insert(layout.weight(i, j));
                    }
                    if (layout.hasPhaseBiases()) {
                        EXPECT_EQ(specs[layout.phaseBias(i, j)].name, "phi" + id(i) + "_" + id(j));
                        used.insert(layout.phaseBias(i, j));
                    }
                }
            }
            EXPECT_EQ(used.size(), specs.size()) << cpgKindName(kind) << " m=" << m << ": every slot once";
        }
    }
}

// The thesis's flat order, by index, for three modules.
TEST(ParameterLayout, IndicesOfThreeModules)
{
    const ParameterLayout nonlinear(CpgKind::Nonlinear, 3);
    EXPECT_EQ(nonlinear.frequency(2), 6u);
    EXPECT_EQ(nonlinear.amplitude(2), 7u);
    EXPECT_EQ(nonlinear.phase(2), 8u);
    EXPECT_EQ(nonlinear.weight(0, 1), 9u);
    EXPECT_EQ(nonlinear.weight(1, 0), 11u);
    EXPECT_EQ(nonlinear.weight(2, 1), 14u);
    EXPECT_EQ(nonlinear.phaseBias(0, 1), 15u);
    EXPECT_EQ(nonlinear.phaseBias(2, 1), 20u);
    EXPECT_EQ(nonlinear.size(), 21u);
    EXPECT_EQ(ParameterLayout(CpgKind::FbNonlinear, 3).size(), 15u);
    EXPECT_FALSE(ParameterLayout(CpgKind::FbNonlinear, 3).hasPhaseBiases());
    EXPECT_EQ(ParameterLayout(CpgKind::Sine, 3).size(), 9u);
    EXPECT_EQ(ParameterLayout(CpgKind::Sine, 0).size(), 0u);
}

// ---------------------------------------------------------------- makeCpg

TEST(MakeCpg, BuildsEveryKindWithMatchingSize)
{
    for (CpgKind kind : kAllKinds) {
        for (int m = 1; m <= 6; ++m) {
            std::unique_ptr<Cpg> cpg = makeCpg(kind, m, defaultParameters(kind, m));
            ASSERT_NE(cpg, nullptr);
            EXPECT_EQ(cpg->kind(), kind);
            EXPECT_EQ(cpg->moduleCount(), m);
            EXPECT_EQ(cpg->targets().size(), std::size_t(m));
            EXPECT_EQ(cpg->time(), 0.0);
        }
    }
}

TEST(MakeCpg, RejectsWrongSizes)
{
    for (CpgKind kind : kAllKinds) {
        for (int m = 1; m <= 4; ++m) {
            std::vector<double> p = defaultParameters(kind, m);
            std::vector<double> shorter(p.begin(), p.end() - 1);
            std::vector<double> longer = p;
            longer.push_back(0.0);
            EXPECT_EQ(makeCpg(kind, m, shorter), nullptr) << cpgKindName(kind) << " m=" << m;
            EXPECT_EQ(makeCpg(kind, m, longer), nullptr) << cpgKindName(kind) << " m=" << m;
            EXPECT_EQ(makeCpg(kind, m, {}), nullptr);
            // Right size for another module count is still wrong.
            EXPECT_EQ(makeCpg(kind, m + 1, p), nullptr);
        }
    }
}

TEST(MakeCpg, RejectsModuleCountBelowOne)
{
    for (CpgKind kind : kAllKinds) {
        EXPECT_EQ(makeCpg(kind, 0, {}), nullptr);
        EXPECT_EQ(makeCpg(kind, -1, {}), nullptr);
    }
}

TEST(MakeCpg, RejectsNonFiniteValuesAnywhere)
{
    const double bad[] = {std::numeric_limits<double>::quiet_NaN(),
                          std::numeric_limits<double>::infinity(),
                          -std::numeric_limits<double>::infinity()};
    for (CpgKind kind : kAllKinds) {
        const std::vector<double> good = defaultParameters(kind, 3);
        for (std::size_t k = 0; k < good.size(); ++k) {
            for (double value : bad) {
                std::vector<double> p = good;
                p[k] = value;
                EXPECT_EQ(makeCpg(kind, 3, p), nullptr) << cpgKindName(kind) << " index " << k;
            }
        }
    }
}

TEST(MakeCpg, DoesNotClampOutOfBoundsValues)
{
    // A = 2 > pi/5, phi = pi/2: an unclamped sine starts at exactly 2.
    std::unique_ptr<Cpg> sine = makeCpg(CpgKind::Sine, 1, std::vector<double>{3.0, 2.0, kPi / 2});
    ASSERT_NE(sine, nullptr);
    EXPECT_DOUBLE_EQ(sine->targets()[0], 2.0);

    // R = 2: the nonlinear output settles to oscillate up to 2R = 4.
    std::unique_ptr<Cpg> nonlinear =
        makeCpg(CpgKind::Nonlinear, 1, std::vector<double>{0.1, 2.0, 0.0});
    ASSERT_NE(nonlinear, nullptr);
    double maxTarget = 0;
    for (int n = 0; n < stepsFor(60, kDt); ++n) {
        nonlinear->step(kDt, {});
        maxTarget = std::max(maxTarget, nonlinear->targets()[0]);
    }
    EXPECT_NEAR(maxTarget, 4.0, 0.01);

    // w = 5 is outside [-1, 1] but accepted.
    std::vector<double> p = nonlinearParameters(CpgKind::FbNonlinear, {0.1, 0.1}, {0.5, 0.5},
                                                {0, 0}, {{0, 5.0}, {5.0, 0}});
    EXPECT_NE(makeCpg(CpgKind::FbNonlinear, 2, p), nullptr);
}

} // namespace
} // namespace loco
