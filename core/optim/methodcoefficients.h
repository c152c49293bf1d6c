// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "requesterror.h"
#include "result.h"

#include <QCoreApplication>
#include <QJsonObject>
#include <QString>

#include <optional>
#include <string>
#include <string_view>

namespace loco {

// A method's population size and coefficients when the user changes them
// from the thesis's (4.2.1, 4.2.2); an unset value keeps the method's
// default. Requests, projects and checkpoints record only the set ones; a
// run's settings text records every value the method used.
struct MethodCoefficients
{
    Q_DECLARE_TR_FUNCTIONS(MethodCoefficients)

public:
    std::optional<int> population;      // PSO particles, GA population, CMA-ES λ
    std::optional<double> c1, c2;       // PSO acceleration toward own best and neighbourhood best
    std::optional<double> inertia;      // PSO inertia weight w
    std::optional<double> mutationRate; // GA mutation probability per gene
    std::optional<double> keepFraction; // GA share kept each generation (1 − generation gap)
    std::optional<double> sigma0;       // CMA-ES initial step size, a fraction of each range

    bool isEmpty() const;
    // The first value out of range or not used by `method`: its JSON key and why.
    Result<void, RequestError> check(std::string_view method) const;
    void insertInto(QJsonObject &object) const;
    // Reads the keys present in `object` into `out`; a key with a
    // non-number value is refused with the reason.
    static Result<void, RequestError> readFrom(const QJsonObject &object, MethodCoefficients &out);

    bool operator==(const MethodCoefficients &) const = default;
};

// The thesis's values, for a form to show before the user edits them.
struct MethodDefaults
{
    int population = 0; // CMA-ES: 0 means 4 + ⌊3 ln n⌋
    double c1 = 2, c2 = 2, inertia = 1, vmax = 0.2;
    double mutationRate = 0.05, keepFraction = 0.4;
    double sigma0 = 0.3;
};
// sigma0 depends on the start: smaller around a travelling-wave start.
MethodDefaults methodDefaults(std::string_view method, bool structuredStarts);

} // namespace loco
