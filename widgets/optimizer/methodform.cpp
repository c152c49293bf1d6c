// SPDX-License-Identifier: GPL-3.0-or-later
#include "methodform.h"

#include <QDoubleSpinBox>
#include <QEvent>
#include <QFormLayout>
#include <QLabel>
#include <QPushButton>

namespace loco {

namespace {

bool isPso(const std::string &m) { return m == "pso" || m == "fe-pso"; }
bool isGa(const std::string &m) { return m == "ga" || m == "fe-ga"; }

} // namespace

MethodForm::MethodForm(QWidget *parent) : QGroupBox(parent)
{
    setObjectName(QStringLiteral("methodGroup"));
    auto *form = new QFormLayout(this);
    form->setFieldGrowthPolicy(QFormLayout::AllNonFixedFieldsGrow);
    // Ranges are the request's (MethodCoefficients::check), so the form cannot accept what a run refuses.
    struct Spec
    {
        const char *objectName;
        const char *key; // as the request's JSON names it
        double lower, upper, step;
        int decimals;
    };
    static constexpr Spec kSpecs[FieldCount] = {
        {"populationSpin", "population", 0, 10000, 1, 0}, {"c1Spin", "c1", 0, 4, 0.1, 2},
        {"c2Spin", "c2", 0, 4, 0.1, 2},                   {"inertiaSpin", "inertia", 0, 2, 0.05, 2},
        {"vmaxSpin", "vmax", 0.01, 1, 0.05, 2},           {"mutationSpin", "mutation_rate", 0, 1, 0.01, 3},
        {"keepSpin", "keep_fraction", 0.01, 0.99, 0.05, 2}, {"sigma0Spin", "sigma0", 0.01, 1, 0.05, 2},
    };
    for (int f = 0; f < FieldCount; ++f) {
        Row &row = m_rows[static_cast<std::size_t>(f)];
        row.label = new QLabel(this);
        row.spin = new QDoubleSpinBox(this);
        row.spin->setObjectName(QLatin1String(kSpecs[f].objectName));
        row.spin->setRange(kSpecs[f].lower, kSpecs[f].upper);
        row.spin->setSingleStep(kSpecs[f].step);
        row.spin->setDecimals(kSpecs[f].decimals);
        row.label->setBuddy(row.spin);
        form->addRow(row.label, row.spin);
        const QString key = QLatin1String(kSpecs[f].key);
        connect(row.spin, &QDoubleSpinBox::valueChanged, this, [this, f, key] {
            if (m_updating)
                return;
            m_rows[static_cast<std::size_t>(f)].edited = true;
            Q_EMIT edited(key);
        });
    }
    m_hybridNote = new QLabel(this);
    m_hybridNote->setWordWrap(true);
    form->addRow(m_hybridNote);
    m_reset = new QPushButton(this);
    m_reset->setObjectName(QStringLiteral("thesisValuesButton"));
    form->addRow(QString(), m_reset);
    connect(m_reset, &QPushButton::clicked, this, [this] {
        for (Row &row : m_rows)
            row.edited = false;
        showDefaults();
        Q_EMIT edited(QStringLiteral("coefficients"));
    });
    retranslate();
    showDefaults();
}

bool MethodForm::uses(Field field) const
{
    switch (field) {
    case Population: return isPso(m_method) || isGa(m_method) || m_method == "cmaes";
    case C1:
    case C2:
    case Inertia:
    case Vmax: return isPso(m_method);
    case MutationRate:
    case KeepFraction: return isGa(m_method);
    case Sigma0: return m_method == "cmaes";
    case FieldCount: break;
    }
    return false;
}

void MethodForm::setMethod(const std::string &method, bool structuredStarts)
{
    m_method = method;
    m_structuredStarts = structuredStarts;
    showDefaults();
    retranslate(); // the population's label names the method's word for it
}

void MethodForm::showDefaults()
{
    const MethodDefaults d = methodDefaults(m_method, m_structuredStarts);
    const double defaults[FieldCount] = {double(d.population), d.c1, d.c2, d.inertia, d.vmax,
                                         d.mutationRate, d.keepFraction, d.sigma0};
    m_updating = true;
    // CMA-ES's λ follows the parameter count unless set: 0 says so.
    m_rows[Population].spin->setMinimum(m_method == "cmaes" ? 0 : isGa(m_method) ? 5 : 2);
    for (int f = 0; f < FieldCount; ++f) {
        Row &row = m_rows[static_cast<std::size_t>(f)];
        const bool used = uses(Field(f));
        row.label->setVisible(used);
        row.spin->setVisible(used);
        if (!row.edited)
            row.spin->setValue(defaults[f]);
    }
    m_updating = false;
    m_hybridNote->setVisible(m_method == "hybrid");
}

std::optional<double> MethodForm::editedValue(Field field) const
{
    const Row &row = m_rows[static_cast<std::size_t>(field)];
    if (!uses(field) || !row.edited)
        return std::nullopt;
    return row.spin->value();
}

MethodCoefficients MethodForm::coefficients() const
{
    MethodCoefficients c;
    if (const auto size = editedValue(Population); size && *size > 0)
        c.population = static_cast<int>(*size);
    c.c1 = editedValue(C1);
    c.c2 = editedValue(C2);
    c.inertia = editedValue(Inertia);
    c.mutationRate = editedValue(MutationRate);
    c.keepFraction = editedValue(KeepFraction);
    c.sigma0 = editedValue(Sigma0);
    return c;
}

std::optional<double> MethodForm::vmax() const
{
    return editedValue(Vmax);
}

void MethodForm::setValues(const MethodCoefficients &c, std::optional<double> vmax)
{
    const std::optional<double> values[FieldCount] = {
        c.population ? std::optional<double>(*c.population) : std::nullopt,
        c.c1, c.c2, c.inertia, vmax, c.mutationRate, c.keepFraction, c.sigma0};
    m_updating = true;
    for (int f = 0; f < FieldCount; ++f) {
        Row &row = m_rows[static_cast<std::size_t>(f)];
        row.edited = values[f].has_value();
        if (values[f])
            row.spin->setValue(*values[f]);
    }
    m_updating = false;
    showDefaults();
}

void MethodForm::retranslate()
{
    setTitle(tr("Method settings"));
    const char *population = isPso(m_method) ? QT_TR_NOOP("&Particles:")
                             : m_method == "cmaes" ? QT_TR_NOOP("Offspring &λ:")
                                                   : QT_TR_NOOP("&Population:");
    m_rows[Population].label->setText(tr(population));
    m_rows[Population].spin->setSpecialValueText(m_method == "cmaes" ? tr("4 + ⌊3 ln n⌋") : QString());
    m_rows[Population].spin->setToolTip(tr("Candidates evaluated per iteration (thesis: 20 particles, 150 individuals; "
                                           "CMA-ES: 4 + ⌊3 ln n⌋ for n parameters)"));
    m_rows[C1].label->setText(tr("c&1 (own best):"));
    m_rows[C1].spin->setToolTip(tr("PSO: acceleration toward the particle's own best position (thesis: 2)"));
    m_rows[C2].label->setText(tr("c&2 (neighbours' best):"));
    m_rows[C2].spin->setToolTip(tr("PSO: acceleration toward the best position in the particle's neighbourhood (thesis: 2)"));
    m_rows[Inertia].label->setText(tr("&Inertia w:"));
    m_rows[Inertia].spin->setToolTip(tr("PSO: share of the velocity kept from one iteration to the next (thesis: 1)"));
    m_rows[Vmax].label->setText(tr("Maximal &speed v_max:"));
    m_rows[Vmax].spin->setToolTip(tr("PSO: largest step per iteration, a fraction of each parameter's range (thesis: 0.2)"));
    m_rows[MutationRate].label->setText(tr("M&utation rate:"));
    m_rows[MutationRate].spin->setToolTip(tr("GA: probability that a gene is replaced by a random value (thesis: 0.05)"));
    m_rows[KeepFraction].label->setText(tr("&Kept share:"));
    m_rows[KeepFraction].spin->setToolTip(tr("GA: share of the population kept each generation, 1 − generation gap (thesis: 0.4)"));
    m_rows[Sigma0].label->setText(tr("Initial step &σ0:"));
    m_rows[Sigma0].spin->setToolTip(tr("CMA-ES: first step size, a fraction of each parameter's range (0.3; 0.2 around a "
                                       "travelling-wave start)"));
    m_hybridNote->setText(tr("Hybrid: five PSO runs of 20 iterations, then a GA seeded with their best, each with the "
                             "thesis's settings."));
    m_reset->setText(tr("Thesis values"));
    m_reset->setToolTip(tr("Forget the edits above: every field shows and uses the method's default again"));
}

void MethodForm::changeEvent(QEvent *event)
{
    if (event->type() == QEvent::LanguageChange)
        retranslate();
    QGroupBox::changeEvent(event);
}

} // namespace loco
