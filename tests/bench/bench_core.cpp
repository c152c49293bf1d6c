// SPDX-License-Identifier: GPL-3.0-or-later
// Micro-benchmarks: parsing a robot, one CPG step, one simulated second.
#include "cpg/cpg.h"
#include "cpg/travellingwave.h"
#include "fitness/evaluation.h"
#include "organism/gridfile.h"
#include "organism/gridparser.h"
#include "optim/optimizerfactory.h"

#include <benchmark/benchmark.h>

#include <cmath>
#include <string>

namespace {

loco::Organism robot(const char *name)
{
    return loco::loadGridFile(std::string(LOCO_SOURCE_DIR) + "/robots/" + name + ".grid").organism;
}

void parseQuadruped(benchmark::State &state)
{
    const std::string text = "name: q\n^..^\n^..^\n^..^\n>>>>\nv..v\nv..v\nv..v\n";
    for (auto _ : state)
        benchmark::DoNotOptimize(loco::parseGrid(text, "q.grid"));
}
BENCHMARK(parseQuadruped);

void nonlinearCpgStep(benchmark::State &state)
{
    const int m = static_cast<int>(state.range(0));
    std::vector<double> params;
    for (const auto &spec : loco::cpgParameterSpecs(loco::CpgKind::Nonlinear, m))
        params.push_back((spec.lower + spec.upper) / 2);
    auto cpg = loco::makeCpg(loco::CpgKind::Nonlinear, m, params);
    for (auto _ : state) {
        cpg->step(0.01, {});
        benchmark::DoNotOptimize(cpg->targets().data());
    }
}
BENCHMARK(nonlinearCpgStep)->Arg(5)->Arg(16);

void simulateOneSecond(benchmark::State &state, const char *name)
{
    const loco::Organism organism = robot(name);
    const loco::Simulator simulator(organism, loco::SimConfig());
    const auto wave = loco::travellingWave(organism.moduleCount(), -3.0, M_PI / 5, 0.2);
    for (auto _ : state)
        benchmark::DoNotOptimize(loco::evaluate(simulator, loco::CpgKind::Sine, wave, {loco::Task::Forward, {}, 1.0}));
    state.SetItemsProcessed(state.iterations() * 120); // steps per run: 1 s + settle
}
BENCHMARK_CAPTURE(simulateOneSecond, snake5, "snake5");
BENCHMARK_CAPTURE(simulateOneSecond, quadruped, "quadruped");

// One iteration of an optimizer's own work (ask + tell) on the snake5 sine
// problem's box, with a cheap synthetic fitness: the optimizer overhead that
// docs/performance.md compares with the cost of the iteration's simulations.
void optimizerIteration(benchmark::State &state, const char *method, int dimension)
{
    loco::Bounds bounds{Eigen::VectorXd::Zero(dimension), Eigen::VectorXd::Ones(dimension)};
    auto optimizer = loco::makeOptimizer(method, bounds, 1, "snake5", loco::CpgKind::Sine);
    long long candidates = 0;
    for (auto _ : state) {
        const auto batch = optimizer->ask();
        std::vector<double> fitness;
        for (const Eigen::VectorXd &x : batch)
            fitness.push_back(-(x.array() - 0.3).square().sum());
        candidates += static_cast<long long>(batch.size());
        optimizer->tell(fitness);
    }
    state.counters["candidates_per_iteration"] = double(candidates) / double(state.iterations());
}
BENCHMARK_CAPTURE(optimizerIteration, pso_15, "pso", 15);
BENCHMARK_CAPTURE(optimizerIteration, fe_pso_15, "fe-pso", 15);
BENCHMARK_CAPTURE(optimizerIteration, ga_15, "ga", 15);
BENCHMARK_CAPTURE(optimizerIteration, fe_ga_15, "fe-ga", 15);
BENCHMARK_CAPTURE(optimizerIteration, cmaes_15, "cmaes", 15);
BENCHMARK_CAPTURE(optimizerIteration, pso_55, "pso", 55);
BENCHMARK_CAPTURE(optimizerIteration, fe_ga_55, "fe-ga", 55);
BENCHMARK_CAPTURE(optimizerIteration, cmaes_55, "cmaes", 55);

} // namespace

BENCHMARK_MAIN();
