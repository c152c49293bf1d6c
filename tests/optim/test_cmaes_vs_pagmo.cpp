// SPDX-License-Identifier: GPL-3.0-or-later
// Our CMA-ES against pagmo2's cmaes (the reference peer): on the 10-D
// sphere and rotated ellipsoid (target 1e-8) and Rosenbrock (1e-6), the
// median over seeds 1..10 of our evaluations to the target is at most
// 1.2x pagmo's.
//
// Equivalent settings: the same λ (pagmo takes it from the population
// size), σ0 = 0.3 of the box width for both (pagmo starts with C = diag of
// the squared widths, so its sigma0 is relative to the width too), the same
// box and, per seed, the same random start point. pagmo takes its initial
// mean from the best individual of the population, so it gets a population
// of λ copies of the start point; those λ evaluations happen before its
// first generation and are not counted (we never evaluate the start).
// pagmo's stopping tolerances are 0 so only the budget ends a run.
//
// Remaining differences: pagmo uses the older h_σ test and caps the σ
// factor at exp(0.6); it evaluates unclamped samples (force_bounds = false:
// its clamping distorts the update), we clamp with a penalty.

#include "cmaesbenchmarks.h"
#include "optim/cmaes.h"

#include <gtest/gtest.h>
#include <pagmo/algorithm.hpp>
#include <pagmo/algorithms/cmaes.hpp>
#include <pagmo/population.hpp>
#include <pagmo/problem.hpp>

#include <algorithm>
#include <cstdio>
#include <functional>
#include <limits>
#include <vector>

namespace loco {
namespace {

using Objective = std::function<double(const Eigen::VectorXd &)>;

constexpr int kDimension = 10;
constexpr double kSigma0 = 0.3;
constexpr long long kBudget = 40000;
constexpr double kMiss = std::numeric_limits<double>::infinity();

// Counts evaluations and remembers the first one that reached the target.
struct Counter
{
    double target = 0;
    long long evaluations = 0;
    long long hitAt = -1;

    void record(double f)
    {
        ++evaluations;
        if (hitAt < 0 && f <= target)
            hitAt = evaluations;
    }
    double result() const { return hitAt < 0 ? kMiss : double(hitAt); }
};

// pagmo needs a default-constructible, copyable problem: it points at the
// objective and the counter, which outlive every copy.
struct Udp
{
    const Objective *objective = nullptr;
    Counter *counter = nullptr;
    const Bounds *bounds = nullptr;

    pagmo::vector_double fitness(const pagmo::vector_double &x) const
    {
        const double f = (*objective)(Eigen::Map<const Eigen::VectorXd>(x.data(), Eigen::Index(x.size())));
        counter->record(f);
        return {f};
    }
    std::pair<pagmo::vector_double, pagmo::vector_double> get_bounds() const
    {
        return {pagmo::vector_double(bounds->lower.data(), bounds->lower.data() + bounds->lower.size()),
                pagmo::vector_double(bounds->upper.data(), bounds->upper.data() + bounds->upper.size())};
    }
};

Eigen::VectorXd startPoint(const Bounds &bounds, std::uint64_t seed)
{
    Random random(1000 + seed);
    Eigen::VectorXd x(bounds.dimension());
    for (int i = 0; i < bounds.dimension(); ++i)
        x[i] = random.uniform(bounds.lower[i], bounds.upper[i]);
    return x;
}

double ours(const Objective &f, const Bounds &bounds, std::uint64_t seed, double target)
{
    Cmaes cmaes(bounds, {.lambda = 0, .sigma0 = kSigma0, .start = startPoint(bounds, seed), .startFitness = {}}, seed);
    Counter counter{target, 0, -1};
    while (counter.hitAt < 0 && counter.evaluations < kBudget) {
        std::vector<double> fitness;
        for (const Eigen::VectorXd &x : cmaes.ask()) {
            const double v = f(x);
            counter.record(v);
            fitness.push_back(-v);
        }
        cmaes.tell(fitness);
    }
    return counter.result();
}

#if defined(__SANITIZE_ADDRESS__)
#define LOCO_ASAN 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define LOCO_ASAN 1
#endif
#endif

// libpagmo is built without ASan, and under ASan Eigen code compiled here
// switches to Eigen's own aligned allocator (Eigen/src/Core/util/Memory.h),
// so the buffers libpagmo allocated inside pagmo::cmaes must not be freed
// by the (inline) destructor compiled here. Under ASan the algorithms stay
// alive, reachable from a static, so LeakSanitizer does not report them.
void retire(pagmo::algorithm &&algorithm)
{
#ifdef LOCO_ASAN
    static auto &kept = *new std::vector<pagmo::algorithm>;
    kept.push_back(std::move(algorithm));
#else
    pagmo::algorithm discarded(std::move(algorithm));
#endif
}

double theirs(const Objective &f, const Bounds &bounds, int lambda, std::uint64_t seed, double target)
{
    Counter counter{target, 0, -1};
    pagmo::problem problem{Udp{&f, &counter, &bounds}};
    pagmo::population population{problem, 0u, unsigned(seed)};
    const Eigen::VectorXd start = startPoint(bounds, seed);
    for (int k = 0; k < lambda; ++k)
        population.push_back(pagmo::vector_double(start.data(), start.data() + start.size()));
    counter = Counter{target, 0, -1};

    // One generation per evolve(); memory keeps the adapted state between calls.
    pagmo::algorithm algorithm{pagmo::cmaes(1u, -1, -1, -1, -1, kSigma0, 0.0, 0.0, true, false, unsigned(seed))};
    while (counter.hitAt < 0 && counter.evaluations < kBudget)
        population = algorithm.evolve(population);
    retire(std::move(algorithm));
    return counter.result();
}

double median(std::vector<double> v)
{
    std::sort(v.begin(), v.end());
    const std::size_t mid = v.size() / 2;
    return v.size() % 2 ? v[mid] : (v[mid - 1] + v[mid]) / 2;
}

void compare(const char *name, const Objective &f, const Bounds &bounds, double target)
{
    const int lambda = Cmaes(bounds, {}, 1).lambda();
    std::vector<double> a, b;
    for (std::uint64_t seed = 1; seed <= 10; ++seed) {
        a.push_back(ours(f, bounds, seed, target));
        b.push_back(theirs(f, bounds, lambda, seed, target));
    }
    const auto list = [](const std::vector<double> &v) {
        for (double e : v)
            std::printf(" %.0f", e);
        std::printf("\n");
    };
    const double ma = median(a), mb = median(b);
    std::printf("%s (lambda %d, target %g): median evaluations ours %.0f, pagmo %.0f, ratio %.3f\n", name, lambda,
                target, ma, mb, ma / mb);
    std::printf("  ours: ");
    list(a);
    std::printf("  pagmo:");
    list(b);
    std::fflush(stdout);
    EXPECT_LT(ma, kMiss) << name;
    EXPECT_LE(ma, 1.2 * mb) << name;
}

TEST(CmaesVsPagmo, Sphere10D)
{
    compare("sphere", bench::sphere, bench::box(kDimension, -5, 5), 1e-8);
}

TEST(CmaesVsPagmo, RotatedEllipsoid10D)
{
    compare("rotated ellipsoid", bench::RotatedEllipsoid(kDimension), bench::box(kDimension, -5, 5), 1e-8);
}

TEST(CmaesVsPagmo, Rosenbrock10D)
{
    compare("rosenbrock", bench::rosenbrock, bench::box(kDimension, -2, 2), 1e-6);
}

} // namespace
} // namespace loco
