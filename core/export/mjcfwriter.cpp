// SPDX-License-Identifier: GPL-3.0-or-later
#include "mjcfwriter.h"

#include "bodytree.h"
#include "exporttext.h"
#include "organismcomment.h"

#include <cstddef>
#include <numbers>
#include <sstream>
#include <vector>

namespace loco {

namespace {

// The simulator's hinge stops (core/sim/odeworld.cpp, docs/simulation.md).
constexpr double kHingeRange = std::numbers::pi / 2;

std::size_t at(int i)
{
    return static_cast<std::size_t>(i);
}

// The simulator's motor is a velocity servo, velocity = gain × (target −
// angle), that ODE enforces with up to torqueLimit. MuJoCo's equivalent is
// force = kv × (gain × (ctrl − q) − q̇), i.e. a position servo with
// kp = gain × kv and damping kv. kv is the torque per rad/s of velocity
// error: the full torque at an error of maxJointSpeed.
double servoDamping(const SimConfig &config)
{
    return mjcfServoDamping(config);
}

class MjcfWriter
{
public:
    MjcfWriter(const Organism &organism, const SimConfig &config)
        : m_organism(organism), m_config(config), m_tree(buildBodyTree(organism, config.moduleSize, TreeOrder::DocksFirst))
    {
        m_children.resize(m_tree.model.halves.size());
        m_jointOf.assign(m_tree.model.halves.size(), nullptr);
        for (const TreeJoint &j : m_tree.joints) {
            m_children[at(j.parentHalf)].push_back(j.childHalf);
            m_jointOf[at(j.childHalf)] = &j;
        }
    }

    std::string write()
    {
        writeHeader();
        m_out << "  <worldbody>\n"
              << "    <geom name=\"ground\" type=\"plane\" size=\"0 0 1\" condim=\"3\" friction=\""
              << friction() << "\" rgba=\"0.8 0.8 0.8 1\"/>\n";
        writeBody(m_tree.root, 2);
        m_out << "  </worldbody>\n";
        writeExclusions();
        writeLoopConnects();
        writeActuators();
        m_out << "</mujoco>\n";
        return m_out.str();
    }

private:
    const HalfBox &half(int h) const { return m_tree.model.halves[at(h)]; }

    // Sliding friction only, as ODE's contacts have; condim 3 reads no more.
    std::string friction() const { return roundTripNumber(m_config.friction) + " 0 0"; }

    void writeHeader()
    {
        const double kv = servoDamping(m_config);
        m_out << "<?xml version=\"1.0\"?>\n<!--\n"
              << organismComment(m_organism, "MJCF", m_config)
              << "  Bodies m<i>_body and m<i>_head per module i; m1_body is the free root. Joint m<i>_hinge\n"
              << "  is module i's hinge: a positive angle lifts (pitch) or turns counter-clockwise (yaw)\n"
              << "  its head half. Actuator m<i>_servo takes the target angle (rad) as its control, so\n"
              << "  a CPG's target vector is the control vector as it is. The simulator's velocity servo\n"
              << "  (velocity = gain (target - angle), at most effort) as a position servo:\n"
              << "  force = kv (gain (ctrl - q) - qdot), kv = effort / velocity = " << roundTripNumber(kv)
              << " N m s/rad,\n"
              << "  gain " << roundTripNumber(m_config.gain) << " 1/s, |force| <= " << roundTripNumber(m_config.torqueLimit)
              << " N m. Friction " << roundTripNumber(m_config.friction) << ", time step "
              << roundTripNumber(m_config.dt) << " s (SimConfig dt).\n";
        if (m_tree.lockedHinges() > 0)
            m_out << "  Hinges whose two halves a docking loop ties together cannot move in the simulator;\n"
                  << "  they have no joint here.\n";
        m_out << "  Every dock is a child body without a joint: the simulator's rigid parts are rigid here.\n";
        if (!m_tree.loopHinges.empty())
            m_out << "  Hinges that close a loop: one on the line of a joint between the same two parts is\n"
                  << "  that joint (its servo drives it, geared +-1); any other is two connect equalities on\n"
                  << "  its axis, without a servo.\n";
        m_out << "-->\n<mujoco model=\"" << xmlEscape(m_organism.name()) << "\">\n"
              << "  <compiler angle=\"radian\" inertiafromgeom=\"false\"/>\n"
              // The implicit integrator takes the servo's damping into the
              // step, so a stiff servo is stable at the simulator's dt.
              << "  <option timestep=\"" << roundTripNumber(m_config.dt) << "\" gravity=\"0 0 "
              << roundTripNumber(m_config.gravity) << "\" integrator=\"implicit\" cone=\"pyramidal\"/>\n";
        // MuJoCo 2.2 preallocates contacts and constraint rows (100 and 500
        // by default: the quadruped's 32 halves on the ground need more):
        // room for 16 contacts a half, 4 rows each (a pyramid of condim 3),
        // a row per hinge limit and 6 per loop hinge's connects.
        const std::size_t halves = m_tree.model.halves.size();
        const std::size_t contacts = 16 * halves;
        const std::size_t rows = 4 * contacts + m_tree.model.hinges.size() + 6 * m_tree.loopHinges.size();
        m_out << "  <size nconmax=\"" << contacts << "\" njmax=\"" << rows << "\"/>\n";
    }

    void writeBody(int h, int depth)
    {
        const std::string indent(at(2 * depth), ' ');
        const HalfBox &box = half(h);
        const Eigen::Vector3d &frame = m_tree.frame[at(h)];
        const int parent = m_tree.parent[at(h)];
        const Eigen::Vector3d pos = parent < 0 ? frame : Eigen::Vector3d(frame - m_tree.frame[at(parent)]);
        const std::string name = halfName(box);
        const double mass = m_config.moduleMass / 2;
        const std::string offset = vectorText(box.centre - frame);
        m_out << indent << "<body name=\"" << name << "\" pos=\"" << vectorText(pos) << "\">\n";
        if (parent < 0)
            m_out << indent << "  <freejoint name=\"root\"/>\n";
        if (const TreeJoint *j = m_jointOf[at(h)]; j && j->moves)
            m_out << indent << "  <joint name=\"m" << j->moduleA << "_hinge\" type=\"hinge\" axis=\""
                  << vectorText(j->axis) << "\" limited=\"true\" range=\"" << roundTripNumber(-kHingeRange) << ' '
                  << roundTripNumber(kHingeRange) << "\"/>\n";
        m_out << indent << "  <inertial pos=\"" << offset << "\" mass=\"" << roundTripNumber(mass)
              << "\" diaginertia=\"" << vectorText(boxInertia(mass, box.size)) << "\"/>\n"
              // MJCF boxes are sized by half edges.
              << indent << "  <geom name=\"" << name << "\" type=\"box\" size=\"" << vectorText(box.size / 2)
              << "\" pos=\"" << offset << "\" condim=\"3\" friction=\"" << friction() << "\" rgba=\""
              << vectorText(halfColour(box)) << " 1\"/>\n";
        for (int child : m_children[at(h)])
            writeBody(child, depth + 1);
        m_out << indent << "</body>\n";
    }

    // MuJoCo never collides a body with its parent; the simulator never
    // collides the two halves of a module (not parent and child where a
    // hinge closes a loop) or the halves of docked modules either.
    void writeExclusions()
    {
        const RobotModel &model = m_tree.model;
        std::ostringstream rows;
        for (std::size_t a = 0; a < model.halves.size(); ++a) {
            for (std::size_t b = a + 1; b < model.halves.size(); ++b) {
                const int ma = model.halves[a].moduleId, mb = model.halves[b].moduleId;
                if (ma != mb && !model.docked[at(ma)][at(mb)])
                    continue;
                if (m_tree.parent[a] == static_cast<int>(b) || m_tree.parent[b] == static_cast<int>(a))
                    continue;
                rows << "    <exclude body1=\"" << halfName(model.halves[a]) << "\" body2=\""
                     << halfName(model.halves[b]) << "\"/>\n";
            }
        }
        if (!rows.str().empty())
            m_out << "  <contact>\n" << rows.str() << "  </contact>\n";
    }

    // A hinge closing a loop off any joint's line: two ball joints on its
    // axis, half a module apart, leave the two halves its one rotation.
    // MJCF's connect anchor is in body1's frame, axis aligned at rest.
    void writeLoopConnects()
    {
        std::ostringstream rows;
        for (const LoopHinge &loop : m_tree.loopHinges) {
            if (loop.sharedWith != 0)
                continue;
            const HingeSpec &hinge = m_tree.model.hinges[at(loop.moduleId - 1)];
            const Eigen::Vector3d local = hinge.anchor - m_tree.frame[at(loop.halfA)];
            const Eigen::Vector3d along = hinge.axis * (m_config.moduleSize / 4);
            for (int side : {-1, 1})
                rows << "    <connect name=\"m" << loop.moduleId << "_hinge_" << (side < 0 ? 'a' : 'b') << "\" body1=\""
                     << halfName(half(loop.halfA)) << "\" body2=\"" << halfName(half(loop.halfB)) << "\" anchor=\""
                     << vectorText(local + side * along) << "\"/>\n";
        }
        if (!rows.str().empty())
            m_out << "  <equality>\n" << rows.str() << "  </equality>\n";
    }

    void writeActuators()
    {
        const double kv = servoDamping(m_config);
        const double kp = m_config.gain * kv;
        const std::string range = roundTripNumber(-kHingeRange) + ' ' + roundTripNumber(kHingeRange);
        const std::string limit = roundTripNumber(-m_config.torqueLimit) + ' ' + roundTripNumber(m_config.torqueLimit);
        // Which joint each module's servo turns, and which way.
        std::vector<int> jointModule(m_tree.model.hinges.size() + 1, 0);
        std::vector<double> gear(m_tree.model.hinges.size() + 1, 1.0);
        for (const TreeJoint &j : m_tree.joints)
            if (j.hinge && j.moves)
                jointModule[at(j.moduleA)] = j.moduleA;
        for (const LoopHinge &loop : m_tree.loopHinges) {
            jointModule[at(loop.moduleId)] = loop.sharedWith;
            gear[at(loop.moduleId)] = loop.sign;
        }
        std::ostringstream rows;
        for (const HingeSpec &h : m_tree.model.hinges) {
            if (h.locked || jointModule[at(h.moduleId)] == 0)
                continue;
            rows << "    <general name=\"m" << h.moduleId << "_servo\" joint=\"m" << jointModule[at(h.moduleId)]
                 << "_hinge\"" << (gear[at(h.moduleId)] < 0 ? " gear=\"-1\"" : "") << " ctrllimited=\"true\" ctrlrange=\"" << range << "\" forcelimited=\"true\" forcerange=\""
                 << limit << "\" gaintype=\"fixed\" gainprm=\"" << roundTripNumber(kp)
                 << "\" biastype=\"affine\" biasprm=\"0 " << roundTripNumber(-kp) << ' ' << roundTripNumber(-kv)
                 << "\"/>\n";
        }
        if (!rows.str().empty())
            m_out << "  <actuator>\n" << rows.str() << "  </actuator>\n";
    }

    const Organism &m_organism;
    const SimConfig &m_config;
    const BodyTree m_tree;
    std::vector<std::vector<int>> m_children;   // per half, in tree order
    std::vector<const TreeJoint *> m_jointOf;   // per half: the joint that carries it
    std::ostringstream m_out;
};

} // namespace

double mjcfServoDamping(const SimConfig &config)
{
    return config.torqueLimit / config.maxJointSpeed;
}

std::string organismToMjcf(const Organism &organism, const SimConfig &config)
{
    return MjcfWriter(organism, config).write();
}

} // namespace loco
