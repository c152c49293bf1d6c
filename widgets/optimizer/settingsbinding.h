// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "document/describedcommand.h"
#include "document/optimizersettings.h"

#include <QObject>
#include <QPointer>

#include <vector>

namespace loco {

class OptimizationForm;
class StudioDocument;

// The Optimizer dock's form bound to the document's settings. Each user
// edit of the form becomes a SetSettingsCommand (edits of one field in a
// row merge, so spinning the arrows is one undo step), and the form shows
// whatever the document holds (an undo, a project opened); a value the form
// already shows is not set again, so no edit echoes. Without a document the
// form alone holds the values.
class SettingsBinding final : public QObject
{
    Q_OBJECT
    Q_DISABLE_COPY_MOVE(SettingsBinding)

public:
    explicit SettingsBinding(OptimizationForm *form); // a child of the form

    void setDocument(StudioDocument *document);
    // The document's settings (the form's without a document).
    OptimizerSettings values() const;

    // Changes made whole rather than typed, each one undo step named by
    // `describe`: a request given whole (a script, a checkpoint) goes through
    // the form first, so choices that do not apply to its method or CPG
    // (CMA-ES's starts for PSO, say) fall away and the document never holds
    // settings the form could not show.
    void setRequest(const OptimizationRequest &request, DescribedCommand::Describe describe);
    void setTrainingScenarios(const std::vector<FailureScenario> &scenarios, DescribedCommand::Describe describe);
    void clearTrainingScenarios();
    void setCheckpointPath(const QString &path);

private:
    void commitEdit(const QString &field);
    void push(const OptimizerSettings &settings, const QString &field, DescribedCommand::Describe describe);
    DescribedCommand::Describe fieldEdit(const QString &field) const;
    void showDocumentSettings();

    OptimizationForm *m_form;
    QPointer<StudioDocument> m_document;
};

} // namespace loco
