// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "cpg/cpg.h"
#include "document/namedgait.h"

#include <QWidget>

#include <optional>
#include <vector>

class QLabel;
class QPushButton;
class QTableWidget;
class QTableWidgetItem;

namespace loco {

class StudioDocument;

// The current gait's CPG parameters by name (cpgParameterSpecs) with their
// bounds. A value outside its bounds (or not a number) is refused: the cell
// keeps the old value and is marked. "Apply as new gait" adds the edited
// parameters as "<name> (edited)" and selects it; the original is kept.
class ParameterEditor final : public QWidget
{
    Q_OBJECT
    Q_DISABLE_COPY_MOVE(ParameterEditor)

public:
    enum Column { NameColumn, ValueColumn, LowerColumn, UpperColumn, ColumnCount };

    explicit ParameterEditor(StudioDocument *document, QWidget *parent = nullptr);

    QTableWidget *table() const { return m_table; }
    int parameterCount() const { return static_cast<int>(m_values.size()); }
    double value(int row) const { return m_values.at(static_cast<std::size_t>(row)); }
    const ParameterSpec &spec(int row) const { return m_specs.at(static_cast<std::size_t>(row)); }
    // As editing the value cell: false (and the row marked) when refused.
    bool setValue(int row, double value);
    bool isModified() const { return m_values != m_original; }

public Q_SLOTS:
    // Adds the edited gait to the document and selects it; its index, or -1.
    int applyAsNewGait();
    void revert();

Q_SIGNALS:
    void valueRefused(int row, const QString &reason);

protected:
    void changeEvent(QEvent *event) override;

private:
    void loadCurrentGait();
    std::optional<NamedGait> shownGait() const;
    void itemEdited(QTableWidgetItem *item);
    bool accept(int row, double value, QString *reason) const;
    void showValue(int row);
    void markRefused(int row, const QString &reason);
    void updateState();
    void retranslate();

    StudioDocument *m_document;
    QLabel *m_title = nullptr;
    QTableWidget *m_table = nullptr;
    QLabel *m_status = nullptr;
    QPushButton *m_apply = nullptr;
    QPushButton *m_revert = nullptr;
    // The gait shown: the current one, or the built-in wave when none is chosen.
    std::optional<NamedGait> m_source;
    std::vector<ParameterSpec> m_specs;
    std::vector<double> m_original;
    std::vector<double> m_values;
};

} // namespace loco
