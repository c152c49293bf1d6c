// SPDX-License-Identifier: GPL-3.0-or-later
// The evaluation thread pool: every job once, results independent of threads.
#include "optim/evaluator.h"

#include <gtest/gtest.h>

#include <sys/resource.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <stdexcept>
#include <thread>

using namespace loco;

TEST(Evaluator, RunsEveryJobExactlyOnce)
{
    for (int threads : {1, 2, 4}) {
        Evaluator evaluator(threads);
        EXPECT_EQ(evaluator.threads(), threads);
        std::vector<std::atomic<int>> hits(1000);
        evaluator.run(hits.size(), [&](std::size_t i) { hits[i].fetch_add(1); });
        for (const auto &h : hits)
            ASSERT_EQ(h.load(), 1) << threads;
    }
}

TEST(Evaluator, ResultsDoNotDependOnTheThreadCount)
{
    auto compute = [](int threads) {
        Evaluator evaluator(threads);
        std::vector<double> out(257);
        evaluator.run(out.size(), [&](std::size_t i) {
            double x = double(i);
            for (int k = 0; k < 1000; ++k)
                x = std::sin(x) + 1.0 / (k + 1);
            out[i] = x;
        });
        return out;
    };
    EXPECT_EQ(compute(1), compute(2));
    EXPECT_EQ(compute(1), compute(3));
}

TEST(Evaluator, ManySmallBatchesDoNotLoseOrRepeatJobs)
{
    Evaluator evaluator(2);
    std::atomic<long> total{0};
    for (int batch = 0; batch < 2000; ++batch)
        evaluator.run(static_cast<std::size_t>(batch % 5), [&](std::size_t i) { total += long(i) + 1; });
    long expected = 0;
    for (int batch = 0; batch < 2000; ++batch)
        for (int i = 0; i < batch % 5; ++i)
            expected += i + 1;
    EXPECT_EQ(total.load(), expected);
}

TEST(Evaluator, RethrowsAJobsExceptionAfterTheBatch)
{
    Evaluator evaluator(2);
    std::atomic<int> ran{0};
    EXPECT_THROW(evaluator.run(50,
                               [&](std::size_t i) {
                                   ++ran;
                                   if (i == 7)
                                       throw std::runtime_error("job 7");
                               }),
                 std::runtime_error);
    EXPECT_EQ(ran.load(), 50);
    // The pool still works afterwards.
    std::atomic<int> again{0};
    evaluator.run(10, [&](std::size_t) { ++again; });
    EXPECT_EQ(again.load(), 10);
}

// The studio's evaluators run in the background: the pool's threads at the
// lowest priority, the caller's thread as it was, and the same results.
TEST(Evaluator, BackgroundPoolThreadsRunAtTheLowestPriority)
{
    const auto niceOfThisThread = [] { return getpriority(PRIO_PROCESS, static_cast<id_t>(gettid())); };
    const int callerNice = niceOfThisThread();
    std::vector<int> nice(64, -100);
    std::vector<pid_t> tid(64, 0);
    {
        Evaluator evaluator(3, ThreadPriority::Background);
        evaluator.run(nice.size(), [&](std::size_t i) {
            nice[i] = niceOfThisThread();
            tid[i] = gettid();
            std::this_thread::sleep_for(std::chrono::milliseconds(1)); // let every thread take some
        });
    }
    bool poolRan = false;
    for (std::size_t i = 0; i < nice.size(); ++i) {
        if (tid[i] == gettid()) {
            EXPECT_EQ(nice[i], callerNice); // the caller lowers itself if it wants to
        } else {
            poolRan = true;
            EXPECT_EQ(nice[i], 19);
        }
    }
    EXPECT_TRUE(poolRan);
    EXPECT_EQ(niceOfThisThread(), callerNice);

    // Normal leaves the pool at the caller's priority.
    Evaluator normal(2);
    std::vector<int> plain(16, -100);
    normal.run(plain.size(), [&](std::size_t i) { plain[i] = niceOfThisThread(); });
    for (int n : plain)
        EXPECT_EQ(n, callerNice);
}
