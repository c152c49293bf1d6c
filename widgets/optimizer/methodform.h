// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "optim/methodcoefficients.h"

#include <QGroupBox>

#include <array>
#include <optional>
#include <string>

class QDoubleSpinBox;
class QLabel;
class QPushButton;

namespace loco {

// The chosen method's population size and coefficients, as a group of the
// Optimizer dock: particles, c1, c2, w and v_max for PSO; population,
// mutation rate and kept share for the GA; λ and σ0 for CMA-ES. Fields
// show the thesis's values until the user edits them; only edited values
// reach the request (so projects written before keep their meaning), and
// "Thesis values" forgets the edits.
class MethodForm final : public QGroupBox
{
    Q_OBJECT
    Q_DISABLE_COPY_MOVE(MethodForm)

public:
    explicit MethodForm(QWidget *parent = nullptr);

    // Shows the fields `method` uses, with its defaults where not edited.
    void setMethod(const std::string &method, bool structuredStarts);
    // The edited values the current method uses.
    MethodCoefficients coefficients() const;
    std::optional<double> vmax() const;
    // A request's values: the given ones count as edited, the others follow the defaults.
    void setValues(const MethodCoefficients &coefficients, std::optional<double> vmax);

Q_SIGNALS:
    // The user changed a coefficient ("c1", "sigma0", ...) or pressed
    // "Thesis values" ("coefficients"); not emitted by setValues or setMethod.
    void edited(const QString &field);

protected:
    void changeEvent(QEvent *event) override;

private:
    enum Field { Population, C1, C2, Inertia, Vmax, MutationRate, KeepFraction, Sigma0, FieldCount };
    struct Row
    {
        QLabel *label = nullptr;
        QDoubleSpinBox *spin = nullptr;
        bool edited = false;
    };

    bool uses(Field field) const;
    std::optional<double> editedValue(Field field) const;
    void showDefaults();
    void retranslate();

    std::array<Row, FieldCount> m_rows{};
    QLabel *m_hybridNote = nullptr;
    QPushButton *m_reset = nullptr;
    std::string m_method = "cmaes";
    bool m_structuredStarts = true;
    bool m_updating = false;
};

} // namespace loco
