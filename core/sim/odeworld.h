// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "modulescales.h"
#include "robotmodel.h"
#include "simconfig.h"
#include "steprandom.h"
#include "worldsnapshot.h"

#include <ode/ode.h>

#include <vector>

namespace loco {

// One ODE world holding one robot on a ground plane: one body per rigid part,
// one box geom per half, one hinge per module (none where a loop locks it),
// and contacts wherever bodies touch. Each world has its own threading
// implementation, so worlds may step concurrently in different threads
// (ODE's shared default crashes there). Not copyable; one thread at a time.
class OdeWorld final
{
public:
    // `massScale`: per module, × config.moduleMass (empty: all 1; modulescales.h).
    OdeWorld(const RobotModel &model, const SimConfig &config, const std::vector<double> &massScale = {});
    ~OdeWorld();
    OdeWorld(const OdeWorld &) = delete;
    OdeWorld &operator=(const OdeWorld &) = delete;

    // Collision detection, one dWorldStep/dWorldQuickStep of config.dt, and
    // clearing the contacts: collide() then solve().
    void step()
    {
        collide();
        solve();
    }
    // The two halves of step(), apart so a profile can time them.
    void collide();
    void solve();

    int moduleCount() const { return static_cast<int>(m_hinges.size()); }
    // Hinge angle of module `index` (0-based), positive as in docs/robot-format.md.
    double hingeAngle(int index) const;
    // Its rate (rad/s); 0 for a locked hinge.
    double hingeRate(int index) const;
    // Motor: target angular velocity and the torque available to reach it.
    void setMotor(int index, double velocity, double maxTorque);
    bool hingeLocked(int index) const { return m_hinges[static_cast<std::size_t>(index)] == nullptr; }
    // Distance between the hinge anchors as seen from its two bodies.
    double hingeDrift(int index) const;

    const std::vector<dBodyID> &bodies() const { return m_bodies; }
    // World position of module `index`'s centre (its hinge anchor on the body half).
    Eigen::Vector3d moduleCentre(int index) const;
    void snapshot(WorldSnapshot &out) const;
    int contactCount() const { return m_lastContacts; }

private:
    static void nearCallback(void *data, dGeomID a, dGeomID b);
    void collidePair(dGeomID a, dGeomID b);

    const RobotModel &m_model;
    SimConfig m_config;
    dThreadingImplementationID m_threading = nullptr;
    dWorldID m_world = nullptr;
    dSpaceID m_space = nullptr;
    dJointGroupID m_contacts = nullptr;
    dGeomID m_ground = nullptr;
    std::vector<dBodyID> m_bodies;           // per rigid part
    std::vector<dGeomID> m_geoms;            // per collision box
    std::vector<std::vector<bool>> m_ignorePair; // per box pair: same module or docked neighbours
    std::vector<Eigen::Vector3d> m_halfInBody;   // per half, offset in its part's frame
    std::vector<dJointID> m_hinges;          // per module, nullptr when locked
    std::vector<Eigen::Vector3d> m_centreInBody; // per module, in its body half's part frame
    StepRandom m_stepRandom;                 // QuickStep's row shuffles (steprandom.h)
    int m_lastContacts = 0;
    int m_contactsThisStep = 0;
};

} // namespace loco
