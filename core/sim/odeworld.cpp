// SPDX-License-Identifier: GPL-3.0-or-later
#include "odeworld.h"

#include <algorithm>
#include <cmath>
#include <cstdarg>
#include <mutex>

namespace loco {

namespace {

// ODE's numeric warnings ("LCP internal error") would flood stderr during an
// optimization; the plausibility guard judges the outcome instead.
void silentMessage(int, const char *, va_list) {}

void initOdeOnce()
{
    static std::once_flag once;
    std::call_once(once, [] {
        dInitODE2(0);
        dSetMessageHandler(&silentMessage);
    });
}

constexpr int kMaxContactsPerPair = 8;

} // namespace

OdeWorld::OdeWorld(const RobotModel &model, const SimConfig &config, const std::vector<double> &massScale)
    : m_model(model), m_config(config)
{
    initOdeOnce();
    // Per-thread ODE data; repeated calls in the same thread are cheap no-ops.
    dAllocateODEDataForThread(dAllocateMaskAll);

    m_world = dWorldCreate();
    m_threading = dThreadingAllocateSelfThreadedImplementation();
    dWorldSetStepThreadingImplementation(m_world, dThreadingImplementationGetFunctions(m_threading), m_threading);
    dWorldSetGravity(m_world, 0, 0, config.gravity);
    dWorldSetERP(m_world, config.erp);
    dWorldSetCFM(m_world, config.cfm);
    dWorldSetQuickStepNumIterations(m_world, config.quickStepIterations);
    dWorldSetAutoDisableFlag(m_world, 0);

    m_space = dSimpleSpaceCreate(nullptr);
    m_contacts = dJointGroupCreate(0);
    m_ground = dCreatePlane(m_space, 0, 0, 1, 0);

    const double halfMass = config.moduleMass / 2;
    for (const RigidPart &part : model.parts) {
        Eigen::Vector3d com = Eigen::Vector3d::Zero();
        for (int h : part.halves)
            com += model.halves[static_cast<std::size_t>(h)].centre;
        com /= double(part.halves.size());

        dBodyID body = dBodyCreate(m_world);
        dBodySetPosition(body, com.x(), com.y(), com.z());
        dMass total;
        dMassSetZero(&total);
        for (int h : part.halves) {
            const HalfBox &half = model.halves[static_cast<std::size_t>(h)];
            dMass box;
            // × 1 when unscaled: the same mass to the last bit.
            const double mass = halfMass * ModuleScales::of(massScale, half.moduleId - 1);
            dMassSetBoxTotal(&box, mass, half.size.x(), half.size.y(), half.size.z());
            const Eigen::Vector3d offset = half.centre - com;
            dMassTranslate(&box, offset.x(), offset.y(), offset.z());
            dMassAdd(&total, &box);
        }
        // The centre of mass is the body origin up to rounding; ODE wants it exact.
        total.c[0] = total.c[1] = total.c[2] = 0;
        dBodySetMass(body, &total);
        m_bodies.push_back(body);
    }

    for (const HalfBox &half : model.halves) {
        const dReal *p = dBodyGetPosition(m_bodies[static_cast<std::size_t>(half.part)]);
        m_halfInBody.emplace_back(half.centre.x() - p[0], half.centre.y() - p[1], half.centre.z() - p[2]);
    }
    for (std::size_t g = 0; g < model.boxes.size(); ++g) {
        const CollisionBox &box = model.boxes[g];
        dGeomID geom = dCreateBox(m_space, box.size.x(), box.size.y(), box.size.z());
        dGeomSetBody(geom, m_bodies[static_cast<std::size_t>(box.part)]);
        dGeomSetOffsetWorldPosition(geom, box.centre.x(), box.centre.y(), box.centre.z());
        dGeomSetData(geom, reinterpret_cast<void *>(g));
        m_geoms.push_back(geom);
    }
    // The two halves of a module and docked neighbours touch by design; every
    // other pair of boxes collides.
    m_ignorePair.assign(model.boxes.size(), std::vector<bool>(model.boxes.size(), false));
    for (std::size_t a = 0; a < model.boxes.size(); ++a)
        for (std::size_t b = 0; b < model.boxes.size(); ++b)
            for (int ma : model.boxes[a].modules)
                for (int mb : model.boxes[b].modules)
                    if (ma == mb || model.docked[static_cast<std::size_t>(ma)][static_cast<std::size_t>(mb)])
                        m_ignorePair[a][b] = true;

    for (const HingeSpec &spec : model.hinges) {
        const dBodyID bodyPart = m_bodies[static_cast<std::size_t>(spec.bodyPart)];
        const dReal *p = dBodyGetPosition(bodyPart);
        m_centreInBody.emplace_back(spec.anchor.x() - p[0], spec.anchor.y() - p[1], spec.anchor.z() - p[2]);
        if (spec.locked) {
            m_hinges.push_back(nullptr);
            continue;
        }
        dJointID joint = dJointCreateHinge(m_world, nullptr);
        // ODE measures body 1 against body 2: attaching the head half first
        // makes a positive angle turn the head about the axis (right hand).
        dJointAttach(joint, m_bodies[static_cast<std::size_t>(spec.headPart)], bodyPart);
        dJointSetHingeAnchor(joint, spec.anchor.x(), spec.anchor.y(), spec.anchor.z());
        dJointSetHingeAxis(joint, spec.axis.x(), spec.axis.y(), spec.axis.z());
        dJointSetHingeParam(joint, dParamLoStop, -M_PI / 2);
        dJointSetHingeParam(joint, dParamHiStop, M_PI / 2);
        dJointSetHingeParam(joint, dParamFMax, 0);
        m_hinges.push_back(joint);
    }
}

OdeWorld::~OdeWorld()
{
    dJointGroupDestroy(m_contacts);
    dSpaceDestroy(m_space); // destroys the geoms too
    dWorldDestroy(m_world);
    dThreadingFreeImplementation(m_threading);
}

void OdeWorld::nearCallback(void *data, dGeomID a, dGeomID b)
{
    static_cast<OdeWorld *>(data)->collidePair(a, b);
}

void OdeWorld::collidePair(dGeomID a, dGeomID b)
{
    if (a != m_ground && b != m_ground
        && m_ignorePair[reinterpret_cast<std::size_t>(dGeomGetData(a))][reinterpret_cast<std::size_t>(dGeomGetData(b))])
        return;
    dContact contacts[kMaxContactsPerPair];
    const int n = dCollide(a, b, std::min(kMaxContactsPerPair, m_config.contactsPerPair), &contacts[0].geom, sizeof(dContact));
    const dBodyID ba = dGeomGetBody(a), bb = dGeomGetBody(b);
    for (int i = 0; i < n; ++i) {
        dContact &c = contacts[i];
        c.surface.mode = dContactApprox1; // friction pyramid scaled by the normal force: Coulomb
        c.surface.mu = m_config.friction;
        dJointID joint = dJointCreateContact(m_world, m_contacts, &c);
        dJointAttach(joint, ba, bb);
    }
    m_contactsThisStep += n;
}

void OdeWorld::collide()
{
    m_contactsThisStep = 0;
    dSpaceCollide(m_space, this, &OdeWorld::nearCallback);
    m_lastContacts = m_contactsThisStep;
}

void OdeWorld::solve()
{
    if (m_config.solver == StepSolver::QuickStep) {
        const ScopedStepRandom shuffles(m_stepRandom);
        dWorldQuickStep(m_world, m_config.dt);
    } else
        dWorldStep(m_world, m_config.dt);
    dJointGroupEmpty(m_contacts);
}

double OdeWorld::hingeAngle(int index) const
{
    const dJointID joint = m_hinges[static_cast<std::size_t>(index)];
    return joint ? dJointGetHingeAngle(joint) : 0.0;
}

double OdeWorld::hingeRate(int index) const
{
    const dJointID joint = m_hinges[static_cast<std::size_t>(index)];
    return joint ? dJointGetHingeAngleRate(joint) : 0.0;
}

void OdeWorld::setMotor(int index, double velocity, double maxTorque)
{
    const dJointID joint = m_hinges[static_cast<std::size_t>(index)];
    if (!joint)
        return;
    dJointSetHingeParam(joint, dParamVel, velocity);
    dJointSetHingeParam(joint, dParamFMax, maxTorque);
}

double OdeWorld::hingeDrift(int index) const
{
    const dJointID joint = m_hinges[static_cast<std::size_t>(index)];
    if (!joint)
        return 0.0;
    dVector3 a1, a2;
    dJointGetHingeAnchor(joint, a1);
    dJointGetHingeAnchor2(joint, a2);
    const double dx = a1[0] - a2[0], dy = a1[1] - a2[1], dz = a1[2] - a2[2];
    return std::sqrt(dx * dx + dy * dy + dz * dz);
}

Eigen::Vector3d OdeWorld::moduleCentre(int index) const
{
    const HingeSpec &spec = m_model.hinges[static_cast<std::size_t>(index)];
    const dBodyID body = m_bodies[static_cast<std::size_t>(spec.bodyPart)];
    const Eigen::Vector3d &local = m_centreInBody[static_cast<std::size_t>(index)];
    dVector3 world;
    dBodyGetRelPointPos(body, local.x(), local.y(), local.z(), world);
    return {world[0], world[1], world[2]};
}

void OdeWorld::snapshot(WorldSnapshot &out) const
{
    out.boxes.resize(m_model.halves.size());
    for (std::size_t h = 0; h < m_model.halves.size(); ++h) {
        const HalfBox &half = m_model.halves[h];
        const dBodyID body = m_bodies[static_cast<std::size_t>(half.part)];
        BoxSnapshot &box = out.boxes[h];
        box.moduleId = half.moduleId;
        box.headHalf = half.head;
        dVector3 p;
        const Eigen::Vector3d &local = m_halfInBody[h];
        dBodyGetRelPointPos(body, local.x(), local.y(), local.z(), p);
        const dReal *r = dBodyGetRotation(body); // 3x4, row-major
        box.position = {p[0], p[1], p[2]};
        box.rotation = {r[0], r[1], r[2], r[4], r[5], r[6], r[8], r[9], r[10]};
        box.size = {half.size.x(), half.size.y(), half.size.z()};
    }
}

} // namespace loco
