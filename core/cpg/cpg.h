// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "cpgkind.h"

#include <cstddef>
#include <memory>
#include <span>
#include <string>
#include <vector>

namespace loco {

// One optimizable parameter: its name as users see it ("f3", "w2_4", ...),
// its box bound from the thesis (4.2.3, 4.2.4) and its unit ("Hz", "rad";
// empty for the dimensionless coupling weights).
struct ParameterSpec
{
    std::string name;
    double lower = 0;
    double upper = 0;
    std::string unit;
};

// A CPG for m modules: produces one target hinge angle per module. Plain C++,
// no allocation in step().
class Cpg
{
public:
    virtual ~Cpg() = default;
    virtual CpgKind kind() const = 0;
    virtual int moduleCount() const = 0;
    // Back to t = 0 with the initial state.
    virtual void reset() = 0;
    // Advances by dt seconds. `measuredAngles` (m values, radians) are the
    // actual hinge angles, used only by the feedback CPG, which needs exactly
    // m of them (its contract, contract.h) and holds them constant
    // over the step; the other kinds ignore the span, so it may be empty.
    virtual void step(double dt, std::span<const double> measuredAngles) = 0;
    // Target angles for the current time, radians, m values.
    virtual std::span<const double> targets() const = 0;
    virtual double time() const = 0;
};

// The flat parameter layout of a CPG kind for m modules (ParameterLayout,
// parameterlayout.h, says where each value sits), with names and bounds.
// Module ids in names are 1-based; "i_j" entries exist only for j != i and
// run row-major (w1_2, w1_3, ..., w2_1, w2_3, ...).
//   sine (3m):            f1 A1 phi1  f2 A2 phi2 ...  (module-major)
//   nonlinear, nonlinear-2s (2m^2+m): f1 R1 theta0_1  f2 R2 theta0_2 ...  then
//                         all w<i>_<j>, then all phi<i>_<j>
//   fb-nonlinear (m^2+2m): f1 R1 theta0_1 ...  then all w<i>_<j>
// Bounds: sine f [0, 0.2] Hz, A [0, pi/5], phi [0, 2pi]; the nonlinear
// kinds f [0, 0.15] Hz, R [0, pi/5], theta0 [0, 2pi], w [-1, 1],
// phi [0, 2pi]. Empty for moduleCount < 1.
std::vector<ParameterSpec> cpgParameterSpecs(CpgKind kind, int moduleCount);

// The length of cpgParameterSpecs(kind, moduleCount) without building it;
// 0 for moduleCount < 1. size_t because 2m^2+m overflows int for large m.
std::size_t cpgParameterCount(CpgKind kind, int moduleCount);

// Builds a CPG from a flat parameter vector laid out as cpgParameterSpecs
// says; nullptr if the size does not match, moduleCount < 1 or a value is
// not finite. Values outside the bounds are used as given: keeping inside
// the box is the optimizer's job, and clamping here would hide its bugs.
std::unique_ptr<Cpg> makeCpg(CpgKind kind, int moduleCount, std::span<const double> parameters);

} // namespace loco
