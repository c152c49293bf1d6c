// SPDX-License-Identifier: GPL-3.0-or-later
#include "settingfieldname.h"

#include <QCoreApplication>

#include <iterator>

namespace loco {

namespace {

struct FieldLabel
{
    const char *field;
    const char *context; // the form whose tr() says the label
    const char *label;   // the label's source text, exactly as that form has it
};

// The same source texts as the forms' labels, so their translations serve here.
constexpr FieldLabel kLabels[] = {
    {"sim.friction", "loco::PhysicsForm", "&Friction:"},
    {"sim.torque_limit", "loco::PhysicsForm", "Motor &torque limit:"},
    {"sim.gain", "loco::PhysicsForm", "Motor &gain:"},
    {"sim.dt", "loco::PhysicsForm", "Time &step:"},
    {"sim.solver", "loco::PhysicsForm", "S&olver:"},
    {"sim_ranges", "loco::PhysicsForm", "Ph&ysics ranges:"},
    {"sim_ranges.clear", "loco::PhysicsForm", "Ph&ysics ranges:"},
    {"sim_ranges.samples", "loco::PhysicsForm", "Ph&ysics ranges:"},
    {"sim_ranges.aggregate", "loco::PhysicsForm", "Ph&ysics ranges:"},
    {"weights.a", "loco::PhysicsForm", "Distance weight &a:"},
    {"weights.b", "loco::PhysicsForm", "Heading weight &b:"},
    {"cpg", "loco::OptimizationForm", "&CPG:"},
    {"method", "loco::OptimizationForm", "&Method:"},
    {"starts", "loco::OptimizationForm", "Start &from:"},
    {"sharing", "loco::OptimizationForm", "Mirrored modules share f and A"},
    {"task", "loco::OptimizationForm", "&Task:"},
    {"budget", "loco::OptimizationForm", "&Budget:"},
    {"seconds", "loco::OptimizationForm", "&Evaluation time:"},
    {"seed", "loco::OptimizationForm", "S&eed:"},
    {"repeats", "loco::OptimizationForm", "Re&peats:"},
    {"threads", "loco::OptimizationForm", "T&hreads:"},
    {"r_min", "loco::OptimizationForm", "&Reliability threshold r_min:"},
    {"true_evaluation_floor", "loco::OptimizationForm", "True evaluation share &P'_E:"},
    {"failures", "loco::OptimizationForm", "&Failure training:"},
    {"scenarios", "loco::OptimizationForm", "&Failure training:"},
    {"aggregate", "loco::OptimizationForm", "&Aggregate:"},
    {"checkpoint", "loco::OptimizationForm", "Check&point file:"},
    {"population", "loco::MethodForm", "&Population:"},
    {"c1", "loco::MethodForm", "c&1 (own best):"},
    {"c2", "loco::MethodForm", "c&2 (neighbours' best):"},
    {"inertia", "loco::MethodForm", "&Inertia w:"},
    {"vmax", "loco::MethodForm", "Maximal &speed v_max:"},
    {"mutation_rate", "loco::MethodForm", "M&utation rate:"},
    {"keep_fraction", "loco::MethodForm", "&Kept share:"},
    {"sigma0", "loco::MethodForm", "Initial step &σ0:"},
    {"coefficients", "loco::MethodForm", "Method settings"},
};

// "Motor &torque limit:" → "Motor torque limit" (a doubled && stays one &).
QString plainLabel(QString label)
{
    label.replace(QLatin1String("&&"), QLatin1String("\x01"));
    label.remove(QLatin1Char('&'));
    label.replace(QLatin1Char('\x01'), QLatin1Char('&'));
    label = label.trimmed();
    if (label.endsWith(QLatin1Char(':')))
        label.chop(1);
    return label;
}

} // namespace

QString settingFieldName(const QString &field)
{
    for (const FieldLabel &l : kLabels)
        if (field == QLatin1String(l.field))
            return plainLabel(QCoreApplication::translate(l.context, l.label));
    return field;
}

} // namespace loco
