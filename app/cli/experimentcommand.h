// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "experiment/experimentoptions.h"

#include <QStringList>

namespace loco::cli {

// `loco experiment SPEC --out DIR [--resume] [--threads T]`: runs a study
// (docs/experiments.md), resumable, spread over MPI ranks under mpirun/srun.
int runExperiment(const QStringList &arguments);

// Runs the study `options` describe; the exit code.
int runStudy(const ExperimentOptions &options);

} // namespace loco::cli
