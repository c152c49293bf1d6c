// SPDX-License-Identifier: GPL-3.0-or-later
#include "methodcoefficients.h"

#include "cmaes.h"
#include "geneticalgorithm.h"
#include "optimizerfactory.h"
#include "particleswarm.h"

#include <QJsonValue>

#include <cmath>
#include <tuple>

namespace loco {

namespace {

bool isPso(std::string_view method) { return method == "pso" || method == "fe-pso"; }
bool isGa(std::string_view method) { return method == "ga" || method == "fe-ga"; }

RequestError problem(const char *key, const QString &why)
{
    return RequestError{std::string(key), why};
}

} // namespace

bool MethodCoefficients::isEmpty() const
{
    return *this == MethodCoefficients{};
}

MethodDefaults methodDefaults(std::string_view method, bool structuredStarts)
{
    MethodDefaults d;
    const PsoSettings pso;
    const GaSettings ga;
    if (isPso(method))
        d.population = pso.particles;
    else if (isGa(method))
        d.population = ga.population;
    d.c1 = pso.c1;
    d.c2 = pso.c2;
    d.inertia = pso.inertia;
    d.vmax = pso.vmax;
    d.mutationRate = ga.mutationRate;
    d.keepFraction = ga.keepFraction;
    d.sigma0 = structuredStarts ? kStartedSigma : CmaesSettings{}.sigma0;
    return d;
}

Result<void, RequestError> MethodCoefficients::check(std::string_view method) const
{
    const bool pso = isPso(method), ga = isGa(method), cmaes = method == "cmaes";
    if (population) {
        if (!pso && !ga && !cmaes)
            return problem("population", tr("applies to pso, fe-pso, ga, fe-ga and cmaes"));
        const int lowest = ga ? 5 : 2;
        if (*population < lowest || *population > 10000)
            return problem("population", tr("must be a whole number %1..10000 for %2").arg(lowest).arg(QString::fromUtf8(method.data(), qsizetype(method.size()))));
    }
    for (auto [key, value, low, high] : {std::tuple{"c1", c1, 0.0, 4.0}, std::tuple{"c2", c2, 0.0, 4.0},
                                         std::tuple{"inertia", inertia, 0.0, 2.0}}) {
        if (!value)
            continue;
        if (!pso)
            return problem(key, tr("applies to pso and fe-pso only"));
        if (!(*value >= low && *value <= high))
            return problem(key, tr("must be in [%1, %2]").arg(low).arg(high));
    }
    if ((mutationRate || keepFraction) && !ga)
        return problem(mutationRate ? "mutation_rate" : "keep_fraction", tr("applies to ga and fe-ga only"));
    if (mutationRate && !(*mutationRate >= 0 && *mutationRate <= 1))
        return problem("mutation_rate", tr("must be in [0, 1]"));
    if (keepFraction && !(*keepFraction > 0 && *keepFraction < 1))
        return problem("keep_fraction", tr("must be in (0, 1)"));
    if (ga) {
        // UNDX draws three parents from the kept pool, and a generation must replace someone.
        const GaSettings defaults;
        const int size = population.value_or(defaults.population);
        const long keep = std::lround(size * keepFraction.value_or(defaults.keepFraction));
        if (keep < 3 || keep >= size)
            return problem(keepFraction ? "keep_fraction" : "population",
                           tr("population × keep fraction must keep at least 3 and replace at least 1 (keeps %1 of %2)")
                               .arg(keep)
                               .arg(size));
    }
    if (sigma0) {
        if (!cmaes)
            return problem("sigma0", tr("applies to cmaes only"));
        if (!(*sigma0 > 0 && *sigma0 <= 1))
            return problem("sigma0", tr("must be in (0, 1] (a fraction of each parameter's range)"));
    }
    return {};
}

void MethodCoefficients::insertInto(QJsonObject &o) const
{
    if (population)
        o.insert(QStringLiteral("population"), *population);
    for (auto [key, value] : {std::pair{"c1", c1}, std::pair{"c2", c2}, std::pair{"inertia", inertia},
                              std::pair{"mutation_rate", mutationRate}, std::pair{"keep_fraction", keepFraction},
                              std::pair{"sigma0", sigma0}}) {
        if (value)
            o.insert(QLatin1String(key), *value);
    }
}

Result<void, RequestError> MethodCoefficients::readFrom(const QJsonObject &o, MethodCoefficients &out)
{
    const QJsonValue size = o.value(QLatin1String("population"));
    if (!size.isUndefined() && !size.isNull()) {
        const double v = size.toDouble(-1);
        if (!size.isDouble() || v != std::floor(v) || v < 0 || v > 1e6)
            return problem("population", tr("must be a whole number"));
        out.population = static_cast<int>(v);
    }
    for (auto [key, target] : {std::pair{"c1", &out.c1}, std::pair{"c2", &out.c2}, std::pair{"inertia", &out.inertia},
                               std::pair{"mutation_rate", &out.mutationRate},
                               std::pair{"keep_fraction", &out.keepFraction}, std::pair{"sigma0", &out.sigma0}}) {
        const QJsonValue v = o.value(QLatin1String(key));
        if (v.isUndefined() || v.isNull())
            continue;
        if (!v.isDouble())
            return problem(key, tr("must be a number"));
        *target = v.toDouble();
    }
    return {};
}

} // namespace loco
