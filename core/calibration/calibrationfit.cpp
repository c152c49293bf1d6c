// SPDX-License-Identifier: GPL-3.0-or-later
#include "calibrationfit.h"

#include "optim/cmaes.h"

#include <nlopt.hpp>

#include <algorithm>
#include <cmath>
#include <limits>

namespace loco {

const char *fitMethodName(FitMethod method)
{
    switch (method) {
    case FitMethod::Bobyqa: return "bobyqa";
    case FitMethod::Sbplx: return "sbplx";
    case FitMethod::Cmaes: return "cmaes";
    }
    return "bobyqa";
}

std::optional<FitMethod> fitMethodFromName(const std::string &name)
{
    for (FitMethod m : {FitMethod::Bobyqa, FitMethod::Sbplx, FitMethod::Cmaes}) {
        if (name == fitMethodName(m))
            return m;
    }
    return std::nullopt;
}

std::vector<std::string> calibrationParameters(const CalibrationRecording &recording)
{
    std::vector<std::string> names{"gain", "max_joint_speed", "torque_limit"};
    if (recording.hasPoses())
        names.push_back("friction");
    return names;
}

namespace {

// The search spans a factor of four either way of the base value: wider
// than any robot of these modules differs from its datasheet, and narrow
// enough that the simulator stays plausible at the corners.
constexpr double kSpan = 4.0;
// The determined range of a fitted value: the values along its axis whose
// cost stays within +5 % of the fit's (plus 1 mrad, so a perfect fit of
// cost 0 still has a range), scanned at these steps in ln(value).
constexpr double kDeterminedRise = 0.05;
constexpr double kDeterminedFloor = 1e-3;
constexpr double kScanSteps[] = {0.01, 0.02, 0.05, 0.1, 0.2, 0.4, 0.8, 1.4};

struct Search
{
    const CalibrationReplay &replay;
    SimConfig base;
    std::vector<const SimConfigField *> fields;
    std::vector<double> lower, upper;          // ln(value / base)
    const std::function<bool(const FitProgress &)> &progress;
    int maxEvaluations = 0;
    int evaluations = 0;
    double bestCost = std::numeric_limits<double>::infinity();
    std::vector<double> best;
    bool cancelled = false;

    SimConfig configAt(const std::vector<double> &x) const
    {
        SimConfig c = base;
        for (std::size_t i = 0; i < fields.size(); ++i) {
            const double v = fieldValue(base, *fields[i]) * std::exp(std::clamp(x[i], lower[i], upper[i]));
            setFieldValue(c, *fields[i], v);
        }
        return c;
    }

    double cost(const std::vector<double> &x)
    {
        const double c = replay.evaluate(configAt(x)).cost;
        ++evaluations;
        // Strictly lower only: the first of equal costs stays, whatever the method.
        if (c < bestCost) {
            bestCost = c;
            best = x;
        }
        if (progress && !progress({evaluations, maxEvaluations, bestCost}))
            cancelled = true;
        return c;
    }
};

double nloptCost(const std::vector<double> &x, std::vector<double> &, void *data)
{
    auto *search = static_cast<std::pair<Search *, nlopt::opt *> *>(data);
    const double c = search->first->cost(x);
    if (search->first->cancelled)
        search->second->force_stop();
    return c;
}

void runNlopt(Search &search, nlopt::algorithm algorithm, std::uint64_t seed)
{
    const auto n = static_cast<unsigned>(search.fields.size());
    nlopt::opt opt(algorithm, n);
    nlopt::srand(static_cast<unsigned long>(seed));
    opt.set_lower_bounds(search.lower);
    opt.set_upper_bounds(search.upper);
    std::pair<Search *, nlopt::opt *> data{&search, &opt};
    opt.set_min_objective(nloptCost, &data);
    opt.set_maxeval(search.maxEvaluations);
    // 0.01 % of a value is far below what a recording determines.
    opt.set_xtol_abs(1e-4);
    opt.set_initial_step(std::vector<double>(n, 0.3));
    std::vector<double> x(n, 0.0);
    double minimum = 0;
    try {
        opt.optimize(x, minimum);
    } catch (const std::exception &) {
        // Forced stop (a cancel) or round-off: the best point seen is kept either way.
    }
}

void runCmaes(Search &search, std::uint64_t seed)
{
    const auto n = static_cast<Eigen::Index>(search.fields.size());
    Bounds bounds{Eigen::Map<const Eigen::VectorXd>(search.lower.data(), n),
                  Eigen::Map<const Eigen::VectorXd>(search.upper.data(), n)};
    CmaesSettings settings;
    settings.sigma0 = 0.15;
    settings.start = Eigen::VectorXd::Zero(n);
    Cmaes cmaes(bounds, settings, seed);
    while (search.evaluations < search.maxEvaluations && !search.cancelled) {
        const std::vector<Eigen::VectorXd> asked = cmaes.ask();
        std::vector<double> fitness;
        for (const Eigen::VectorXd &a : asked)
            fitness.push_back(-search.cost(std::vector<double>(a.data(), a.data() + a.size())));
        cmaes.tell(fitness);
    }
}

} // namespace

Result<CalibrationFit> fitCalibration(const Organism &organism, const CalibrationRecording &recording,
                                      const SimConfig &base, const FitSettings &settings,
                                      const std::function<bool(const FitProgress &)> &progress)
{
    if (recording.moduleCount != organism.moduleCount())
        return plainError("the recording is of " + std::to_string(recording.moduleCount) + " modules, the robot has "
                          + std::to_string(organism.moduleCount()));
    if (auto valid = validateSimConfig(base); !valid)
        return valid.error();
    CalibrationReplay replay(organism, recording);
    const std::vector<std::string> names =
        settings.parameters.empty() ? calibrationParameters(recording) : settings.parameters;
    Search search{replay, base, {}, {}, {}, progress, std::max(1, settings.maxEvaluations), 0,
                  std::numeric_limits<double>::infinity(), {}, false};
    for (const std::string &name : names) {
        const SimConfigField *field = simConfigField(name);
        if (!field || !field->member)
            return plainError("\"" + name + "\" is not a physics setting a calibration can fit");
        const double v = fieldValue(base, *field);
        if (!(v > 0))
            return plainError(name + " must be above 0 to be fitted (it is fitted as a factor)");
        // Inside the field's range; an open lower end keeps a margin above it.
        const double lo = std::max(v / kSpan, field->lower * (field->lowerOpen ? 1.001 : 1.0));
        const double hi = std::min(v * kSpan, field->upper);
        search.fields.push_back(field);
        search.lower.push_back(std::log(std::max(lo, 1e-300) / v));
        search.upper.push_back(std::log(hi / v));
    }
    CalibrationFit fit;
    fit.before = base;
    fit.method = settings.method;
    fit.residualsBefore = replay.evaluate(base);
    const std::vector<double> origin(search.fields.size(), 0.0);
    search.cost(origin);
    switch (settings.method) {
    case FitMethod::Bobyqa: runNlopt(search, nlopt::LN_BOBYQA, settings.seed); break;
    case FitMethod::Sbplx: runNlopt(search, nlopt::LN_SBPLX, settings.seed); break;
    case FitMethod::Cmaes: runCmaes(search, settings.seed); break;
    }
    if (search.cancelled)
        return plainError("calibration cancelled");
    fit.after = search.configAt(search.best);
    fit.residualsAfter = replay.evaluate(fit.after);
    const double j0 = fit.residualsAfter.cost;
    const double limit = j0 * (1 + kDeterminedRise) + kDeterminedFloor;
    for (std::size_t i = 0; i < search.fields.size(); ++i) {
        FittedParameter p;
        p.name = search.fields[i]->name;
        p.before = fieldValue(base, *search.fields[i]);
        p.value = fieldValue(fit.after, *search.fields[i]);
        const double lo = search.lower[i], hi = search.upper[i];
        // Outwards along this field alone, the farthest step whose cost
        // stays within the limit: a scan, not a curvature, because contact
        // makes the cost rough (a nearer step may be above it, a farther
        // one below).
        double low = search.best[i], high = search.best[i];
        for (int side : {-1, 1}) {
            for (double step : kScanSteps) {
                std::vector<double> x = search.best;
                x[i] = std::clamp(search.best[i] + side * step, lo, hi);
                if (replay.evaluate(search.configAt(x)).cost <= limit)
                    (side < 0 ? low : high) = x[i];
                if (x[i] == lo || x[i] == hi)
                    break;
            }
        }
        p.low = p.before * std::exp(low);
        p.high = p.before * std::exp(high);
        fit.parameters.push_back(p);
    }
    fit.simulations = replay.evaluations();
    return fit;
}

std::vector<SensitivityRow> calibrationSensitivity(const Organism &organism, const CalibrationRecording &recording,
                                                   const SimConfig &base)
{
    CalibrationReplay replay(organism, recording);
    const double reference = replay.evaluate(base).cost;
    std::vector<SensitivityRow> rows;
    for (const char *name : {"gain", "max_joint_speed", "torque_limit", "module_mass", "friction", "erp", "cfm"}) {
        const SimConfigField *field = simConfigField(name);
        SensitivityRow row{name, 0, 0};
        for (double factor : {0.8, 1.2}) {
            SimConfig c = base;
            setFieldValue(c, *field, fieldValue(base, *field) * factor);
            (factor < 1 ? row.costLower : row.costHigher) = replay.evaluate(c).cost - reference;
        }
        rows.push_back(row);
    }
    const int n = organism.moduleCount();
    for (const char *list : {"gain_scale", "torque_scale", "mass_scale"}) {
        for (int m = 0; m < n; ++m) {
            SensitivityRow row{std::string(list) + "[" + std::to_string(m) + "]", 0, 0};
            for (double factor : {0.8, 1.2}) {
                ModuleScales scales;
                std::vector<double> ones(static_cast<std::size_t>(n), 1.0);
                ones[static_cast<std::size_t>(m)] = factor;
                (list[0] == 'g' ? scales.gain : list[0] == 't' ? scales.torque : scales.mass) = ones;
                (factor < 1 ? row.costLower : row.costHigher) = replay.evaluate(base, scales).cost - reference;
            }
            rows.push_back(row);
        }
    }
    return rows;
}

} // namespace loco
