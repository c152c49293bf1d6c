// SPDX-License-Identifier: GPL-3.0-or-later
// FailurePanel's parts for failure adaptation: the robot's diagnosis, the
// gait library's dialog and its map.
#include "failurepanel.h"

#include "failuremapplot.h"
#include "gaitlibrarydialog.h"
#include "librarymatrix.h"
#include "robotdiagnosisview.h"
#include "document/studiodocument.h"

#include <QLabel>
#include <QPushButton>

namespace loco {

void FailurePanel::setRobotDiagnosis(const Diagnosis &diagnosis)
{
    m_diagnosis->setDiagnosis(diagnosis);
}

void FailurePanel::clearRobotDiagnosis()
{
    m_diagnosis->clear();
}

GaitLibraryDialog *FailurePanel::libraryDialog()
{
    if (!m_libraryDialog) {
        m_libraryDialog = new GaitLibraryDialog(m_document, this);
        m_libraryDialog->setEvaluationThreads(m_threads);
    }
    return m_libraryDialog;
}

void FailurePanel::showLibraryDialog()
{
    libraryDialog()->show();
    m_libraryDialog->raise();
}

// The library's map stands in for an evaluated one until the next
// evaluation: the healthy, robust and library gait per library scenario.
void FailurePanel::showLibraryMap()
{
    if (!m_matrix.isEmpty() && !m_showsLibrary)
        return;
    const FailureMatrix library = m_document->libraryFits() ? libraryMatrix(*m_document->library()) : FailureMatrix();
    m_showsLibrary = !library.isEmpty();
    m_matrix = library;
    m_matrixGaits.assign(m_matrix.gaitNames.size(), -1); // a click plays the scenario with the current gait
    if (m_showsLibrary) {
        m_plot->setMatrix(m_matrix);
        showStatus([count = m_matrix.scenarios.size()] {
            return tr("Gait library: %1 scenarios, each with its own gait beside the healthy and the robust gait.")
                .arg(count);
        });
    } else {
        m_plot->clearMatrix();
    }
    updateButtons();
}

} // namespace loco
