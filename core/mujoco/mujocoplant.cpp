// SPDX-License-Identifier: GPL-3.0-or-later
#include "mujocoplant.h"

#include "export/mjcfwriter.h"
#include "sim/heading.h"

#include <Eigen/Dense>

#include <cmath>
#include <cstdio>

namespace loco {

namespace {

std::string moduleName(int id, const char *what)
{
    return "m" + std::to_string(id) + what;
}

double norm3(const mjtNum *v)
{
    return std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
}

} // namespace

Result<std::unique_ptr<MujocoPlant>> MujocoPlant::create(const Organism &organism, const SimConfig &config,
                                                         const FailureScenario &failures, const ModuleScales &scales,
                                                         std::optional<double> servoKv)
{
    auto model = loadMjcf(organismToMjcf(organism, config), organism.name());
    if (!model)
        return model.error();
    std::unique_ptr<MujocoPlant> plant(new MujocoPlant(std::move(*model), organism, config, scales, servoKv));
    plant->setFailures(failures);
    return plant;
}

MujocoPlant::MujocoPlant(MjModelPtr model, const Organism &organism, const SimConfig &config,
                         const ModuleScales &scales, std::optional<double> servoKv)
    : m_model(std::move(model)), m_config(config), m_scales(scales),
      m_kv(servoKv ? *servoKv : mjcfServoDamping(config))
{
    mjModel *m = m_model.get();
    const RobotModel robot = buildRobotModel(organism, config.moduleSize);
    for (const HingeSpec &h : robot.hinges) {
        Module module;
        module.actuator = mj_name2id(m, mjOBJ_ACTUATOR, moduleName(h.moduleId, "_servo").c_str());
        if (module.actuator >= 0) {
            // Hinges on one line share a joint (docs/export.md): the servo's
            // joint and gear say which and which way.
            const int joint = m->actuator_trnid[2 * module.actuator];
            module.qpos = m->jnt_qposadr[joint];
            module.dof = m->jnt_dofadr[joint];
            module.gear = m->actuator_gear[6 * module.actuator];
        }
        module.bodyHalf = mj_name2id(m, mjOBJ_BODY, moduleName(h.moduleId, "_body").c_str());
        module.headHalf = mj_name2id(m, mjOBJ_BODY, moduleName(h.moduleId, "_head").c_str());
        module.locked = h.locked;
        module.axis = h.axis;
        // Each module's mass on both of its halves, inertia with it.
        const double massScale = ModuleScales::of(scales.mass, h.moduleId - 1);
        for (const char *half : {"_body", "_head"}) {
            const int b = mj_name2id(m, mjOBJ_BODY, moduleName(h.moduleId, half).c_str());
            m->body_mass[b] *= massScale;
            for (int k = 0; k < 3; ++k)
                m->body_inertia[3 * b + k] *= massScale;
        }
        m_modules.push_back(module);
    }
    m_data.reset(mj_makeData(m));
    mj_setConst(m, m_data.get()); // the derived masses of the scaled bodies
    m_angles.assign(m_modules.size(), 0.0);
    m_rates.assign(m_modules.size(), 0.0);
    m_failures.assign(m_modules.size(), ModuleFailure{});
    reset();
    // The module centres at rest, in their bodies' frames (axis aligned at rest).
    for (std::size_t i = 0; i < m_modules.size(); ++i) {
        const mjtNum *p = m_data->xpos + 3 * m_modules[i].bodyHalf;
        m_modules[i].centreInBody = robot.hinges[i].anchor - Eigen::Vector3d(p[0], p[1], p[2]);
    }
    m_restCentres = centres();
}

void MujocoPlant::setFailures(const FailureScenario &failures)
{
    for (std::size_t i = 0; i < m_modules.size(); ++i)
        m_failures[i] = failures.failure(static_cast<int>(i) + 1);
    configureServos();
}

// force = kp (ctrl − q) − kv q̇, within ±torque: the MJCF's servo with this
// module's scales and health.
void MujocoPlant::configureServos()
{
    mjModel *m = m_model.get();
    for (std::size_t i = 0; i < m_modules.size(); ++i) {
        const int a = m_modules[i].actuator;
        if (a < 0)
            continue;
        const int index = static_cast<int>(i);
        double gain = m_config.gain * ModuleScales::of(m_scales.gain, index);
        double torque = m_config.torqueLimit * ModuleScales::of(m_scales.torque, index);
        double kv = m_kv;
        const ModuleFailure &f = m_failures[i];
        switch (f.health) {
        case ModuleHealth::Healthy: break;
        case ModuleHealth::Stuck:
            gain = m_config.stuckGain;
            torque = m_config.stuckTorque;
            break;
        case ModuleHealth::Limp:
            gain = 0;
            kv = 0;
            torque = 0;
            break;
        case ModuleHealth::Weak: torque *= f.value; break;
        }
        const double kp = gain * kv;
        m->actuator_gainprm[mjNGAIN * a] = kp;
        m->actuator_biasprm[mjNBIAS * a + 1] = -kp;
        m->actuator_biasprm[mjNBIAS * a + 2] = -kv;
        m->actuator_forcerange[2 * a] = -torque;
        m->actuator_forcerange[2 * a + 1] = torque;
    }
}

void MujocoPlant::reset()
{
    mj_resetData(m_model.get(), m_data.get());
    mj_forward(m_model.get(), m_data.get());
    readState();
}

void MujocoPlant::readState()
{
    for (std::size_t i = 0; i < m_modules.size(); ++i) {
        const Module &module = m_modules[i];
        if (module.qpos >= 0) {
            m_angles[i] = module.gear * m_data->qpos[module.qpos];
            m_rates[i] = module.gear * m_data->qvel[module.dof];
        } else {
            m_angles[i] = module.locked ? 0.0 : relativeAngle(module);
            m_rates[i] = 0.0; // a passive loop hinge: no joint, no rate to read
        }
    }
}

// The rotation of the head half against the body half about the module's
// axis, for a hinge that is a pair of connect equalities (no joint): both
// frames are world-aligned at rest, so R = R_bodyᵀ R_head is the hinge's
// rotation, sin θ = axis · vee(R − Rᵀ) / 2 and cos θ = (trace R − 1) / 2.
double MujocoPlant::relativeAngle(const Module &module) const
{
    Eigen::Matrix3d body, head;
    for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c) {
            body(r, c) = m_data->xmat[9 * module.bodyHalf + 3 * r + c];
            head(r, c) = m_data->xmat[9 * module.headHalf + 3 * r + c];
        }
    const Eigen::Matrix3d rel = body.transpose() * head;
    const Eigen::Vector3d vee(rel(2, 1) - rel(1, 2), rel(0, 2) - rel(2, 0), rel(1, 0) - rel(0, 1));
    return std::atan2(module.axis.dot(vee) / 2, (rel.trace() - 1) / 2);
}

void MujocoPlant::step(std::span<const double> targets)
{
    for (std::size_t i = 0; i < m_modules.size(); ++i) {
        const int a = m_modules[i].actuator;
        if (a < 0)
            continue;
        const ModuleFailure &f = m_failures[i];
        const double target = f.health == ModuleHealth::Stuck ? f.value : i < targets.size() ? targets[i] : 0.0;
        m_data->ctrl[a] = target;
    }
    mj_step(m_model.get(), m_data.get());
    std::string problem = implausible();
    if (!problem.empty()) {
        m_problem = std::move(problem);
        ++m_resets;
        reset();
        return;
    }
    readState();
}

// The ODE plant's guard (sim/plausibilityguard.h) on MuJoCo's bodies: one
// body per module half here, numbered as MuJoCo does (1 is m1_body).
std::string MujocoPlant::implausible() const
{
    const mjModel *m = m_model.get();
    char text[160];
    for (int b = 1; b < m->nbody; ++b) {
        mjtNum velocity[6]; // angular, then linear, in the world frame
        mj_objectVelocity(m, m_data.get(), mjOBJ_BODY, b, velocity, 0);
        const double spin = norm3(velocity), speed = norm3(velocity + 3);
        const double z = m_data->xpos[3 * b + 2];
        const char *name = mj_id2name(m, mjOBJ_BODY, b);
        if (!std::isfinite(speed + spin + z))
            std::snprintf(text, sizeof text, "body %s has a non-finite state", name);
        else if (speed > m_config.maxLinearSpeed)
            std::snprintf(text, sizeof text, "body %s moves at %.3g m/s (limit %.3g)", name, speed,
                          m_config.maxLinearSpeed);
        else if (spin > m_config.maxAngularSpeed)
            std::snprintf(text, sizeof text, "body %s spins at %.3g rad/s (limit %.3g)", name, spin,
                          m_config.maxAngularSpeed);
        else if (z < m_config.minHeight)
            std::snprintf(text, sizeof text, "body %s is below the ground at z = %.3g m (limit %.3g)", name, z,
                          m_config.minHeight);
        else if (z > m_config.maxHeight)
            std::snprintf(text, sizeof text, "body %s was flung to z = %.3g m (limit %.3g)", name, z,
                          m_config.maxHeight);
        else
            continue;
        return text;
    }
    return {};
}

std::vector<Eigen::Vector3d> MujocoPlant::centres() const
{
    std::vector<Eigen::Vector3d> out;
    for (const Module &module : m_modules) {
        const mjtNum *p = m_data->xpos + 3 * module.bodyHalf;
        const mjtNum *r = m_data->xmat + 9 * module.bodyHalf; // row-major
        const Eigen::Vector3d &c = module.centreInBody;
        out.emplace_back(p[0] + r[0] * c.x() + r[1] * c.y() + r[2] * c.z(),
                         p[1] + r[3] * c.x() + r[4] * c.y() + r[5] * c.z(),
                         p[2] + r[6] * c.x() + r[7] * c.y() + r[8] * c.z());
    }
    return out;
}

PlantPose MujocoPlant::pose() const
{
    const std::vector<Eigen::Vector3d> now = centres();
    Eigen::Vector3d mean = Eigen::Vector3d::Zero();
    for (const Eigen::Vector3d &c : now)
        mean += c / double(now.size());
    return {mean.x(), mean.y(), headingBetween(m_restCentres, now)};
}

} // namespace loco
