// SPDX-License-Identifier: GPL-3.0-or-later
#include "settingsbinding.h"

#include "document/setsettingscommand.h"
#include "document/studiodocument.h"
#include "optimizationform.h"
#include "settingfieldname.h"

namespace loco {

SettingsBinding::SettingsBinding(OptimizationForm *form) : QObject(form), m_form(form)
{
    connect(m_form, &OptimizationForm::edited, this, &SettingsBinding::commitEdit);
}

void SettingsBinding::setDocument(StudioDocument *document)
{
    if (m_document == document)
        return;
    if (m_document)
        disconnect(m_document, nullptr, this, nullptr);
    m_document = document;
    if (m_document) {
        connect(m_document, &StudioDocument::settingsChanged, this, &SettingsBinding::showDocumentSettings);
        showDocumentSettings();
    }
}

OptimizerSettings SettingsBinding::values() const
{
    return m_document ? m_document->settings() : m_form->values();
}

void SettingsBinding::showDocumentSettings()
{
    if (m_document && m_form->values() != m_document->settings())
        m_form->setValues(m_document->settings());
}

// "Change “Seed”", in the language of the moment.
DescribedCommand::Describe SettingsBinding::fieldEdit(const QString &field) const
{
    return [field] { return tr("Change “%1”").arg(settingFieldName(field)); };
}

void SettingsBinding::commitEdit(const QString &field)
{
    if (m_document)
        push(m_form->values(), field, fieldEdit(field));
}

void SettingsBinding::push(const OptimizerSettings &settings, const QString &field, DescribedCommand::Describe describe)
{
    if (settings == m_document->settings())
        return;
    m_document->undoStack()->push(new SetSettingsCommand(m_document, settings, field, std::move(describe)));
}

void SettingsBinding::setRequest(const OptimizationRequest &request, DescribedCommand::Describe describe)
{
    OptimizerSettings shown = values();
    shown.request = request;
    m_form->setValues(shown);
    if (m_document)
        push(m_form->values(), QString(), std::move(describe));
}

void SettingsBinding::setTrainingScenarios(const std::vector<FailureScenario> &scenarios,
                                           DescribedCommand::Describe describe)
{
    if (!m_document) {
        m_form->setTrainingScenarios(scenarios);
        return;
    }
    OptimizerSettings next = m_document->settings();
    next.request.scenarios = scenarios;
    next.request.scenarioSource = OptimizationRequest().scenarioSource;
    push(next, QString(), std::move(describe));
}

void SettingsBinding::clearTrainingScenarios()
{
    if (!m_document) {
        m_form->clearTrainingScenarios();
        return;
    }
    OptimizerSettings next = m_document->settings();
    next.request.scenarios.reset();
    const QString field = QStringLiteral("scenarios");
    push(next, field, fieldEdit(field));
}

void SettingsBinding::setCheckpointPath(const QString &path)
{
    if (!m_document) {
        m_form->setCheckpointPath(path);
        return;
    }
    OptimizerSettings next = m_document->settings();
    next.checkpointPath = path;
    const QString field = QStringLiteral("checkpoint");
    push(next, field, fieldEdit(field));
}

} // namespace loco
