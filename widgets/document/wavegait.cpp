// SPDX-License-Identifier: GPL-3.0-or-later
#include "wavegait.h"

#include "cpg/travellingwave.h"

#include <QCoreApplication>

namespace loco {

Gait travellingWaveGait(const Organism &organism)
{
    Gait gait = gaitFor(organism, CpgKind::Sine, forwardWave(organism.moduleCount()));
    // Same provenance text as `loco gait wave`, so both can be compared.
    gait.provenance.method = waveProvenance(kForwardWave.c, kForwardWave.amplitude, kForwardWave.frequency);
    return gait;
}

QString builtInWaveName()
{
    return QCoreApplication::translate("loco::GaitTableModel", "Travelling wave (built in)");
}

} // namespace loco
