// SPDX-License-Identifier: GPL-3.0-or-later
#include "simconfig.h"

#include <cmath>
#include <cstdio>

namespace loco {

namespace {

// Ranges wide enough for any physical robot of cube modules, narrow enough
// that ODE stays meaningful: a zero step or negative friction is a typo.
constexpr SimConfigField kFields[] = {
    {"dt", &SimConfig::dt, nullptr, 0, 0.1, true, "s"},
    {"erp", &SimConfig::erp, nullptr, 0, 1, false, ""},
    {"cfm", &SimConfig::cfm, nullptr, 0, 1, false, ""},
    {"gravity", &SimConfig::gravity, nullptr, -100, 0, false, "m/s²"},
    {"friction", &SimConfig::friction, nullptr, 0, 10, false, ""},
    {"module_size", &SimConfig::moduleSize, nullptr, 0.01, 1, false, "m"},
    {"module_mass", &SimConfig::moduleMass, nullptr, 0, 100, true, "kg"},
    {"gain", &SimConfig::gain, nullptr, 0, 1000, true, "1/s"},
    {"max_joint_speed", &SimConfig::maxJointSpeed, nullptr, 0, 100, true, "rad/s"},
    {"torque_limit", &SimConfig::torqueLimit, nullptr, 0, 10000, true, "N·m"},
    {"stuck_torque", &SimConfig::stuckTorque, nullptr, 0, 100000, false, "N·m"},
    {"stuck_gain", &SimConfig::stuckGain, nullptr, 0, 1000, false, "1/s"},
    {"settle_time", &SimConfig::settleTime, nullptr, 0, 60, false, "s"},
    {"max_linear_speed", &SimConfig::maxLinearSpeed, nullptr, 0, 1000, true, "m/s"},
    {"max_angular_speed", &SimConfig::maxAngularSpeed, nullptr, 0, 10000, true, "rad/s"},
    {"min_height", &SimConfig::minHeight, nullptr, -10, 0, false, "m"},
    {"max_height", &SimConfig::maxHeight, nullptr, 0, 1000, true, "m"},
    {"max_joint_drift", &SimConfig::maxJointDrift, nullptr, 0, 1, true, "m"},
    {"contacts_per_pair", nullptr, &SimConfig::contactsPerPair, 1, 16, false, ""},
    {"quickstep_iterations", nullptr, &SimConfig::quickStepIterations, 1, 1000, false, ""},
};

std::string number(double v)
{
    char text[32];
    std::snprintf(text, sizeof text, "%g", v);
    return text;
}

} // namespace

SimConfig referenceSimConfig()
{
    SimConfig config;
    config.solver = StepSolver::Step;
    config.contactsPerPair = 4;
    return config;
}

SimConfig fastSimConfig()
{
    SimConfig config;
    config.solver = StepSolver::QuickStep;
    config.quickStepIterations = 20;
    return config;
}

std::string_view solverName(StepSolver s)
{
    return s == StepSolver::Step ? "step" : "quickstep";
}

std::span<const SimConfigField> simConfigFields()
{
    return kFields;
}

const SimConfigField *simConfigField(std::string_view name)
{
    for (const SimConfigField &f : kFields) {
        if (name == f.name)
            return &f;
    }
    return nullptr;
}

double fieldValue(const SimConfig &config, const SimConfigField &field)
{
    return field.member ? config.*field.member : double(config.*field.intMember);
}

void setFieldValue(SimConfig &config, const SimConfigField &field, double value)
{
    if (field.member)
        config.*field.member = value;
    else
        config.*field.intMember = static_cast<int>(value);
}

Result<void> checkFieldValue(const SimConfigField &field, double value)
{
    const bool integer = field.intMember != nullptr;
    const bool inside = std::isfinite(value) && (field.lowerOpen ? value > field.lower : value >= field.lower)
                        && value <= field.upper && (!integer || value == std::floor(value));
    if (inside)
        return success();
    std::string text = std::string("must be ") + (integer ? "an integer " : "") + "in " + (field.lowerOpen ? "(" : "[")
                       + number(field.lower) + ", " + number(field.upper) + "]";
    if (*field.unit)
        text += std::string(" ") + field.unit;
    return Error{{}, 0, 0, std::move(text)};
}

Result<void> validateSimConfig(const SimConfig &config)
{
    for (const SimConfigField &f : kFields) {
        if (auto checked = checkFieldValue(f, fieldValue(config, f)); !checked)
            return Error{{}, 0, 0, std::string(f.name) + " " + checked.error().message};
    }
    if (config.maxHeight <= config.minHeight)
        return Error{{}, 0, 0, "max_height must be above min_height"};
    return success();
}

} // namespace loco
