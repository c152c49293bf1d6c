// SPDX-License-Identifier: GPL-3.0-or-later
// The robot's failure diagnosis measured on recorded walks (docs/protocol.md,
// "Diagnosis"): every single failure of each mode struck at three times
// into a walk of the robot's reference gait, time to diagnosis per mode,
// and false alarms in long healthy walks with sensor noise, on the ODE and
// MuJoCo plants. A measurement, not a test: its figures go in the docs.
//   bench_diagnosis [--minutes N] [--robots a,b,...] [--engine ode|mujoco|both] [--faults-only|--healthy-only]
#include "hardware/modulediagnoser.h"
#include "hardware/robotprofile.h"
#include "hardware/walktrace.h"

#include "gait/gait.h"
#include "organism/gridfile.h"
#include "sim/servoeffectplant.h"
#include "sim/steppingsession.h"

#ifdef LOCO_HAVE_MUJOCO
#include "mujocoplant.h"
#endif

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

using namespace loco;

namespace {

struct Options
{
    double minutes = 10;
    std::vector<std::string> robots{"snake3", "snake4", "snake5", "cross", "s-shape", "quadruped", "lizard"};
    std::vector<std::string> engines{"ode", "mujoco"};
    bool faults = true;
    bool healthy = true;
    DiagnoserSettings settings;
};

std::unique_ptr<RobotPlant> makePlant(const std::string &engine, const Organism &organism, const ServoEffects &effects,
                                      const ModuleScales &scales = {})
{
    std::unique_ptr<RobotPlant> plant;
    if (engine == "ode") {
        plant = std::make_unique<SteppingSession>(organism, SimConfig{}, FailureScenario{}, scales);
    } else {
#ifdef LOCO_HAVE_MUJOCO
        auto mujoco = MujocoPlant::create(organism, SimConfig{}, FailureScenario{}, scales);
        if (!mujoco)
            return nullptr;
        plant = std::move(*mujoco);
#else
        return nullptr;
#endif
    }
    if (effects.any())
        plant = std::make_unique<ServoEffectPlant>(std::move(plant), effects);
    return plant;
}

double percentile(std::vector<double> v, double p)
{
    if (v.empty())
        return NAN;
    std::sort(v.begin(), v.end());
    return v[std::min(v.size() - 1, std::size_t(p * double(v.size() - 1) + 0.5))];
}

// Healthy → something transitions of any module over the whole trace.
int falseAlarms(const WalkTrace &trace, const DiagnoserSettings &settings, std::string *first)
{
    ModuleDiagnoser diagnoser(trace.moduleCount, settings);
    std::vector<ModuleHealth> last(static_cast<std::size_t>(trace.moduleCount), ModuleHealth::Healthy);
    int alarms = 0;
    for (std::size_t i = 0; i < trace.periods(); ++i) {
        diagnoser.observe(trace.timeUs[i], trace.commandedAt(i), trace.anglesAt(i), trace.ratesAt(i));
        for (std::size_t k = 0; k < last.size(); ++k) {
            const ModuleDiagnosis &d = diagnoser.modules()[k];
            if (d.health != last[k] && d.health != ModuleHealth::Healthy && last[k] == ModuleHealth::Healthy) {
                ++alarms;
                if (first && first->empty()) {
                    char text[160];
                    std::snprintf(text, sizeof text, "module %zu %s (%.3f) at %.2f s", k + 1,
                                  std::string(healthName(d.health)).c_str(), d.value, double(d.sinceUs) * 1e-6);
                    *first = text;
                }
            }
            last[k] = d.health;
        }
    }
    return alarms;
}

struct FaultRun
{
    bool right = false;       // the module diagnosed with the mode struck
    double delay = NAN;       // s from onset to that diagnosis
    double value = NAN;
    std::string got;          // what was diagnosed instead, if wrong
    bool otherAlarm = false;  // another module diagnosed
};

FaultRun runFault(const WalkTrace &trace, const DiagnoserSettings &settings, int moduleId, ModuleHealth mode,
                  double onset)
{
    ModuleDiagnoser diagnoser(trace.moduleCount, settings);
    FaultRun run;
    const auto onsetUs = std::uint64_t(onset * 1e6);
    for (std::size_t i = 0; i < trace.periods(); ++i) {
        diagnoser.observe(trace.timeUs[i], trace.commandedAt(i), trace.anglesAt(i), trace.ratesAt(i));
        for (int k = 0; k < trace.moduleCount; ++k) {
            const ModuleDiagnosis &d = diagnoser.modules()[std::size_t(k)];
            if (d.health == ModuleHealth::Healthy)
                continue;
            if (k + 1 != moduleId || d.sinceUs < onsetUs) {
                run.otherAlarm = true;
                continue;
            }
            if (d.health == mode && !run.right && trace.timeUs[i] >= onsetUs) {
                run.right = true;
                run.delay = double(d.sinceUs - onsetUs) * 1e-6;
                run.value = d.value;
            } else if (d.health != mode && run.got.empty()) {
                run.got = std::string(healthName(d.health));
            }
        }
        if (run.right && trace.timeUs[i] > onsetUs + 3000000)
            break;
    }
    return run;
}

void faults(const Options &o)
{
    const ModuleFailure modes[] = {{ModuleHealth::Stuck, 0.0}, {ModuleHealth::Limp, 0.0}, {ModuleHealth::Weak, 0.3}};
    const double onsets[] = {5.0, 9.3, 13.7};
    std::printf("robot engine mode: runs diagnosed(right) wrong missed other-alarms | delay median worst s | stuck angle worst err rad\n");
    for (const std::string &engine : o.engines) {
        for (const std::string &name : o.robots) {
            const GridParseResult grid = loadGridFile(std::string(LOCO_SOURCE_DIR) + "/robots/" + name + ".grid");
            auto gait = loadGaitFile(std::string(LOCO_SOURCE_DIR) + "/tests/data/reference-gaits/" + name + ".json");
            if (!grid.ok() || !gait)
                continue;
            auto plant = makePlant(engine, grid.organism, {});
            if (!plant)
                continue;
            for (const ModuleFailure &mode : modes) {
                std::vector<double> delays;
                int right = 0, wrong = 0, missed = 0, others = 0;
                double angleErr = 0;
                std::string wrongs;
                for (int id = 1; id <= plant->moduleCount(); ++id) {
                    for (double onset : onsets) {
                        FailureScenario s;
                        s.set(id, mode);
                        const TimedFailure f{onset, s};
                        const WalkTrace trace = recordWalk(*plant, *gait, onset + 6, std::span(&f, 1));
                        const FaultRun run = runFault(trace, o.settings, id, mode.health, onset);
                        if (run.right) {
                            ++right;
                            delays.push_back(run.delay);
                            if (run.delay > 1.0)
                                wrongs += " " + std::to_string(id) + "@" + std::to_string(int(onset)) + ":late" +
                                          std::to_string(run.delay).substr(0, 4) + (run.got.empty() ? "" : "/" + run.got);
                            if (mode.health == ModuleHealth::Stuck)
                                angleErr = std::max(angleErr, std::fabs(run.value - mode.value));
                        } else if (!run.got.empty()) {
                            ++wrong;
                            wrongs += " " + std::to_string(id) + "@" + std::to_string(int(onset)) + ":" + run.got;
                        } else {
                            ++missed;
                            wrongs += " " + std::to_string(id) + "@" + std::to_string(int(onset)) + ":missed";
                        }
                        others += run.otherAlarm;
                    }
                }
                std::printf("%-9s %-6s %-5s: %3d %3d %3d %3d %3d | %.2f %.2f | %.3f%s\n", name.c_str(), engine.c_str(),
                            std::string(healthName(mode.health)).c_str(), right + wrong + missed, right, wrong, missed,
                            others, percentile(delays, 0.5), percentile(delays, 1.0), angleErr, wrongs.c_str());
                std::fflush(stdout);
            }
        }
    }
}

void healthy(const Options &o)
{
    ServoEffects noisy;
    noisy.angleNoiseRad = 0.01;
    noisy.encoderStepRad = 0.005;
    std::printf("robot engine sensors: false alarms in %.0f healthy minutes (first)\n", o.minutes);
    for (const std::string &engine : o.engines) {
        for (const std::string &name : o.robots) {
            const GridParseResult grid = loadGridFile(std::string(LOCO_SOURCE_DIR) + "/robots/" + name + ".grid");
            auto gait = loadGaitFile(std::string(LOCO_SOURCE_DIR) + "/tests/data/reference-gaits/" + name + ".json");
            if (!grid.ok() || !gait)
                continue;
            struct Case
            {
                const char *label;
                ServoEffects effects;
                ModuleScales scales;
            };
            std::vector<Case> cases{{"exact", {}, {}}, {"noisy-sensors", noisy, {}}};
            if (name == "snake5") {
                auto worn = loadRobotProfile(std::string(LOCO_SOURCE_DIR) + "/robots/profiles/worn-snake5.json", 5);
                if (worn)
                    cases.push_back({"worn-snake5", worn->effects, worn->scales});
            }
            for (const Case &c : cases) {
                auto plant = makePlant(engine, grid.organism, c.effects, c.scales);
                if (!plant)
                    continue;
                const WalkTrace trace = recordWalk(*plant, *gait, o.minutes * 60, {});
                std::string first;
                const int alarms = falseAlarms(trace, o.settings, &first);
                std::printf("%-9s %-6s %-13s: %d %s\n", name.c_str(), engine.c_str(), c.label, alarms, first.c_str());
                std::fflush(stdout);
            }
        }
    }
}

// One walk, printed: the struck module's command, angle, rate and diagnosis every 50 ms.
void show(const std::string &spec, const std::string &engine, const DiagnoserSettings &settings)
{
    std::vector<std::string> parts;
    std::stringstream in(spec);
    for (std::string item; std::getline(in, item, ':');)
        parts.push_back(item);
    if (parts.size() != 4)
        return;
    const GridParseResult grid = loadGridFile(std::string(LOCO_SOURCE_DIR) + "/robots/" + parts[0] + ".grid");
    auto gait = loadGaitFile(std::string(LOCO_SOURCE_DIR) + "/tests/data/reference-gaits/" + parts[0] + ".json");
    auto plant = makePlant(engine, grid.organism, {});
    const int id = std::stoi(parts[1]);
    auto scenario = FailureScenario::parse(parts[1] + ":" + parts[2], plant->moduleCount());
    const double onset = std::stod(parts[3]);
    const TimedFailure f{onset, *scenario};
    const WalkTrace trace = recordWalk(*plant, *gait, onset + 5, std::span(&f, 1));
    ModuleDiagnoser diagnoser(trace.moduleCount, settings);
    for (std::size_t i = 0; i < trace.periods(); ++i) {
        diagnoser.observe(trace.timeUs[i], trace.commandedAt(i), trace.anglesAt(i), trace.ratesAt(i));
        const double t = double(trace.timeUs[i]) * 1e-6;
        if (i % 5 == 0 && t > onset - 1) {
            const auto k = std::size_t(id - 1);
            const ModuleDiagnosis &d = diagnoser.modules()[k];
            std::printf("%6.2f c %+.3f a %+.3f r %+.3f u %+.3f  %s %.3f\n", t, trace.commandedAt(i)[k],
                        trace.anglesAt(i)[k], trace.ratesAt(i)[k],
                        std::clamp(5 * (trace.commandedAt(i)[k] - trace.anglesAt(i)[k]), -3.2, 3.2),
                        std::string(healthName(d.health)).c_str(), d.value);
        }
    }
}

std::vector<std::string> split(const std::string &text)
{
    std::vector<std::string> out;
    std::stringstream in(text);
    for (std::string item; std::getline(in, item, ',');)
        out.push_back(item);
    return out;
}

} // namespace

int main(int argc, char **argv)
{
    Options o;
    for (int i = 1; i < argc; ++i) {
        const std::string a = argv[i];
        if (a == "--minutes" && i + 1 < argc)
            o.minutes = std::atof(argv[++i]);
        else if (a == "--robots" && i + 1 < argc)
            o.robots = split(argv[++i]);
        else if (a == "--engine" && i + 1 < argc) {
            const std::string e = argv[++i];
            o.engines = e == "both" ? std::vector<std::string>{"ode", "mujoco"} : std::vector<std::string>{e};
        } else if (a == "--show" && i + 1 < argc) {
            show(argv[i + 1], o.engines.front(), o.settings);
            return 0;
        } else if (a == "--set" && i + 1 < argc) {
            // Thresholds to try: --set confirm=0.5 (docs/protocol.md says how they were chosen).
            const std::string kv = argv[++i];
            const auto eq = kv.find('=');
            const std::string key = kv.substr(0, eq);
            const double v = std::atof(kv.c_str() + eq + 1);
            DiagnoserSettings &d = o.settings;
            double *field = key == "window" ? &d.window : key == "minDemand" ? &d.minDemand
                          : key == "followRatio" ? &d.followRatio : key == "weakRatio" ? &d.weakRatio
                          : key == "stillRate" ? &d.stillRate : key == "stillWindow" ? &d.stillWindow
                          : key == "confirm" ? &d.confirm : key == "missedMotion" ? &d.missedMotion : key == "confirmMoving" ? &d.confirmMoving : key == "clear" ? &d.clear
                          : key == "reclassify" ? &d.reclassify : nullptr;
            if (!field) {
                std::fprintf(stderr, "bench_diagnosis: no setting '%s'\n", key.c_str());
                return 2;
            }
            *field = v;
        } else if (a == "--faults-only")
            o.healthy = false;
        else if (a == "--healthy-only")
            o.faults = false;
        else {
            std::fprintf(stderr, "usage: bench_diagnosis [--minutes N] [--robots a,b] [--engine ode|mujoco|both] "
                                 "[--faults-only|--healthy-only]\n");
            return 2;
        }
    }
    if (o.faults)
        faults(o);
    if (o.healthy)
        healthy(o);
    return 0;
}
