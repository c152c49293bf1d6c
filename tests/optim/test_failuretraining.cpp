// SPDX-License-Identifier: GPL-3.0-or-later
// Failure-training modes and the scenario combinations of Eq. 2.2.
#include "../support/resultsupport.h"
#include "optim/failuretraining.h"

#include <QTemporaryDir>
#include <QFile>

#include <gtest/gtest.h>

using namespace loco;
using loco::testsupport::succeeded;
using loco::testsupport::errorOf;
using loco::testsupport::whyNot;

TEST(StuckCombinations, CountIsEquation22)
{
    EXPECT_EQ(stuckCombinations(5, 1).size(), 6u);            // 1 + 5
    EXPECT_EQ(stuckCombinations(5, 2).size(), 16u);           // 1 + 5 + 10
    EXPECT_EQ(stuckCombinations(16, 2).size(), 137u);         // 1 + 16 + 120
    const auto all = stuckCombinations(3, 3);
    EXPECT_EQ(all.size(), 8u);
    EXPECT_TRUE(all.front().isHealthy());
    EXPECT_EQ(all[1].toString(), "1:stuck=0");
    EXPECT_EQ(all.back().toString(), "1:stuck=0,2:stuck=0,3:stuck=0");
}

TEST(FailureTraining, ParsesEveryMode)
{
    EXPECT_EQ(FailureTraining::parse("none", 5)->mode, FailureTraining::Mode::None);
    const auto all = FailureTraining::parse("all:2", 5);
    ASSERT_TRUE(all);
    EXPECT_EQ(all->mode, FailureTraining::Mode::All);
    EXPECT_EQ(all->maxFailed, 2);
    const auto random = FailureTraining::parse("random:1:2", 5);
    ASSERT_TRUE(random);
    EXPECT_EQ(random->count, 2);
    EXPECT_EQ(random->toString(), "random:1:2");
    EXPECT_EQ(FailureTraining::parse("worst:2:5", 5)->mode, FailureTraining::Mode::Worst);
}

TEST(FailureTraining, RejectsBadModes)
{
    EXPECT_EQ(errorOf(FailureTraining::parse("all", 5)).message,
              "expected none, all:K, random:K:N, worst:K:N or scenarios:FILE, got 'all'");
    EXPECT_EQ(errorOf(FailureTraining::parse("all:6", 5)).message, "K must be 1..5 failed modules, got '6'");
    EXPECT_EQ(errorOf(FailureTraining::parse("random:1:7", 5)).message, "N must be 1..6 scenarios, got '7'");
}

TEST(FailureTraining, ReadsAScenarioFile)
{
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("s.json"));
    QFile file(path);
    ASSERT_TRUE(file.open(QIODevice::WriteOnly));
    file.write(R"(["", "2:stuck=0", "3:limp,5:weak=0.5"])");
    file.close();
    const auto t = FailureTraining::parse("scenarios:" + path.toStdString(), 5);
    ASSERT_TRUE(t) << whyNot(t);
    ASSERT_EQ(t->scenarios.size(), 3u);
    EXPECT_TRUE(t->scenarios[0].isHealthy());
    EXPECT_EQ(t->scenarios[2].failure(5).value, 0.5);

    QFile bad(dir.filePath(QStringLiteral("b.json")));
    ASSERT_TRUE(bad.open(QIODevice::WriteOnly));
    bad.write(R"(["2:stuck=0", "9:limp"])");
    bad.close();
    EXPECT_EQ(errorOf(FailureTraining::parse("scenarios:" + bad.fileName().toStdString(), 5)).message,
              "scenario 2: module 9 does not exist (the robot has 5 modules)");
}

TEST(FailureTraining, Aggregates)
{
    const std::vector<double> v{1.0, -2.0, 4.0};
    EXPECT_EQ(aggregateFitness(FailureTraining::Aggregate::Sum, v), 3.0);
    EXPECT_EQ(aggregateFitness(FailureTraining::Aggregate::Mean, v), 1.0);
    EXPECT_EQ(aggregateFitness(FailureTraining::Aggregate::Min, v), -2.0);
}
