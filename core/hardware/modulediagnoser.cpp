// SPDX-License-Identifier: GPL-3.0-or-later
#include "modulediagnoser.h"

#include <algorithm>
#include <cmath>

namespace loco {

ModuleDiagnoser::ModuleDiagnoser(int moduleCount, const DiagnoserSettings &settings)
    : m_settings(settings), m_modules(static_cast<std::size_t>(std::max(moduleCount, 0))),
      m_tracks(m_modules.size())
{
}

void ModuleDiagnoser::reset()
{
    std::fill(m_modules.begin(), m_modules.end(), ModuleDiagnosis{});
    std::fill(m_tracks.begin(), m_tracks.end(), Track{});
    m_started = false;
    m_lastUs = 0;
    ++m_changes;
}

FailureScenario ModuleDiagnoser::scenario() const
{
    FailureScenario out;
    for (std::size_t k = 0; k < m_modules.size(); ++k) {
        const ModuleDiagnosis &d = m_modules[k];
        if (d.health != ModuleHealth::Healthy)
            out.set(static_cast<int>(k) + 1, ModuleFailure{d.health, d.health == ModuleHealth::Limp ? 0.0 : d.value});
    }
    return out;
}

void ModuleDiagnoser::diagnose(std::size_t k, const ModuleDiagnosis &d)
{
    if (m_modules[k] == d)
        return;
    m_modules[k] = d;
    ++m_changes;
}

void ModuleDiagnoser::observe(std::uint64_t nowUs, std::span<const double> commanded, std::span<const double> actual,
                              std::span<const double> rates)
{
    const std::size_t n = std::min({m_tracks.size(), commanded.size(), actual.size(), rates.size()});
    if (!m_started || nowUs <= m_lastUs) {
        // The first reading (or a clock that did not move) only seeds the averages.
        for (std::size_t k = 0; k < n; ++k)
            m_tracks[k].angle = actual[k];
        m_started = true;
        m_lastUs = nowUs;
        return;
    }
    const double dt = double(nowUs - m_lastUs) * 1e-6;
    m_lastUs = nowUs;
    // Exponential averages over `window`, the same weight for every module.
    const double a = 1.0 - std::exp(-dt / m_settings.window);
    const double still = 1.0 - std::exp(-dt / m_settings.stillWindow);
    const double g = m_settings.servoGain;
    const double vmax = m_settings.maxJointSpeed;
    for (std::size_t k = 0; k < n; ++k) {
        Track &t = m_tracks[k];
        // The rate a healthy servo moves at for this error: the
        // reference that stuck, limp and weak modules each miss in their own way.
        const double u = std::clamp(g * (commanded[k] - actual[k]), -vmax, vmax);
        const double r = rates[k];
        t.demand += a * (u * u - t.demand);
        t.follow += a * (r * u - t.follow);
        t.motion += still * (std::fabs(r) - t.motion);
        t.angle += still * (actual[k] - t.angle);
        if (std::fabs(u) >= m_settings.minDemand && r * u >= m_settings.followRatio * u * u)
            t.lastFollowedUs = nowUs;
        // The motion a healthy servo would have made this period and this one did not.
        const double missed = std::max(0.0, std::fabs(u) - (u >= 0 ? r : -r)) * dt;
        judge(k, nowUs, actual[k], missed);
    }
}

void ModuleDiagnoser::judge(std::size_t k, std::uint64_t nowUs, double actual, double missed)
{
    Track &t = m_tracks[k];
    const DiagnoserSettings &s = m_settings;
    if (t.demand < s.minDemand * s.minDemand) {
        // On target, or asked to stay: nothing to learn either way, and
        // what was concluded stands.
        t.suspect = ModuleHealth::Healthy;
        t.following = false;
        return;
    }
    const double ratio = t.follow / t.demand;
    if (ratio >= s.followRatio) {
        t.suspect = ModuleHealth::Healthy;
        if (!t.following) {
            t.following = true;
            t.followingSinceUs = nowUs;
        }
        if (m_modules[k].health != ModuleHealth::Healthy && nowUs - t.followingSinceUs >= std::uint64_t(s.clear * 1e6))
            diagnose(k, ModuleDiagnosis{});
        return;
    }
    t.following = false;
    // It does not follow: still (stuck), moving its own way (limp) or
    // moving the right way too little (weak). A still module lying on its
    // hinge stop fell there: no gearbox sticks exactly at the end of its
    // range while told to leave it, so that is limp, and as sure as a stuck
    // one (the short confirmation).
    const bool onStop = std::fabs(actual) >= s.hingeLimit - s.stopMargin;
    ModuleHealth now = ModuleHealth::Limp;
    if (t.motion < s.stillRate && !onStop)
        now = ModuleHealth::Stuck;
    else if (ratio >= s.weakRatio && !onStop)
        now = ModuleHealth::Weak;
    if (now != t.suspect) {
        t.suspect = now;
        t.suspectSinceUs = nowUs;
        t.missed = 0;
        return;
    }
    t.missed += missed;
    const ModuleDiagnosis &old = m_modules[k];
    // A module diagnosed one way changes mode only on longer evidence: a
    // limp module that lies still for a moment is not stuck.
    const bool changesMode = old.health != ModuleHealth::Healthy && old.health != now;
    const double confirm = now == ModuleHealth::Stuck || onStop ? s.confirm : s.confirmMoving;
    if (nowUs - t.suspectSinceUs < std::uint64_t((changesMode ? std::max(s.reclassify, confirm) : confirm) * 1e6))
        return;
    // A healthy leg pressed on the floor stands still too, but not for
    // long enough to miss this much of its command.
    if (t.missed < s.missedMotion)
        return;
    ModuleDiagnosis d;
    d.health = now;
    d.value = now == ModuleHealth::Stuck ? t.angle : now == ModuleHealth::Weak ? ratio : 0.0;
    d.onsetUs = t.lastFollowedUs != 0 ? t.lastFollowedUs : t.suspectSinceUs;
    d.sinceUs = nowUs;
    if (old.health == now) {
        // The same conclusion: keep its times and value unless a stuck
        // angle moved (the module slipped to another angle).
        if (now != ModuleHealth::Stuck || std::fabs(old.value - d.value) < 0.05)
            return;
        d.onsetUs = old.onsetUs;
    } else if (old.health != ModuleHealth::Healthy) {
        d.onsetUs = old.onsetUs; // reclassified, same fault
    }
    diagnose(k, d);
}

} // namespace loco
