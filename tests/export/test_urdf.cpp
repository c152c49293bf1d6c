// SPDX-License-Identifier: GPL-3.0-or-later
#include "export/urdfwriter.h"
#include "sim/robotmodel.h"
#include "sim/simconfig.h"

#include "exportsupport.h"

#include <QTemporaryDir>
#include <QXmlStreamReader>

#include <Eigen/Core>

#include <cmath>
#include <map>
#include <numbers>
#include <vector>

namespace loco {
namespace {

using exporttest::robot;
using exporttest::robotFromText;

struct UrdfLink
{
    bool hasInertial = false;
    double mass = 0;
    double ixx = 0, iyy = 0, izz = 0, ixy = 0, ixz = 0, iyz = 0;
    Eigen::Vector3d inertialOrigin = Eigen::Vector3d::Zero();
    Eigen::Vector3d visualOrigin = Eigen::Vector3d::Zero();
    Eigen::Vector3d visualSize = Eigen::Vector3d::Zero();
    Eigen::Vector3d collisionOrigin = Eigen::Vector3d::Zero();
    Eigen::Vector3d collisionSize = Eigen::Vector3d::Zero();
};

struct UrdfJoint
{
    std::string name, type, parent, child;
    Eigen::Vector3d origin = Eigen::Vector3d::Zero();
    Eigen::Vector3d axis = Eigen::Vector3d::Zero();
    double lower = 0, upper = 0, effort = 0, velocity = 0;
};

struct Urdf
{
    std::string robotName;
    std::map<std::string, UrdfLink> links;
    std::vector<UrdfJoint> joints;
    std::string comment;
};

Eigen::Vector3d triple(const QStringView text)
{
    const auto parts = text.split(QLatin1Char(' '), Qt::SkipEmptyParts);
    EXPECT_EQ(parts.size(), 3) << text.toString().toStdString();
    Eigen::Vector3d v = Eigen::Vector3d::Zero();
    for (qsizetype i = 0; i < std::min<qsizetype>(3, parts.size()); ++i)
        v[i] = parts[i].toDouble();
    return v;
}

// Just enough of URDF to check what the exporter promises; check_urdf does
// the format itself.
Urdf parseUrdf(const std::string &text)
{
    Urdf urdf;
    QXmlStreamReader xml(QByteArray::fromStdString(text));
    UrdfLink *link = nullptr;
    UrdfJoint *joint = nullptr;
    std::string section; // inertial, visual, collision
    while (!xml.atEnd()) {
        xml.readNext();
        if (xml.isComment() && urdf.comment.empty())
            urdf.comment = xml.text().toString().toStdString();
        if (xml.isEndElement()) {
            const auto n = xml.name();
            if (n == QLatin1String("link"))
                link = nullptr;
            else if (n == QLatin1String("joint"))
                joint = nullptr;
            else if (n == QLatin1String("inertial") || n == QLatin1String("visual") || n == QLatin1String("collision"))
                section.clear();
            continue;
        }
        if (!xml.isStartElement())
            continue;
        const auto n = xml.name();
        const auto a = xml.attributes();
        if (n == QLatin1String("robot")) {
            urdf.robotName = a.value(QLatin1String("name")).toString().toStdString();
        } else if (n == QLatin1String("link")) {
            link = &urdf.links[a.value(QLatin1String("name")).toString().toStdString()];
        } else if (n == QLatin1String("joint")) {
            urdf.joints.push_back({a.value(QLatin1String("name")).toString().toStdString(),
                                   a.value(QLatin1String("type")).toString().toStdString(), {}, {}});
            joint = &urdf.joints.back();
        } else if (n == QLatin1String("inertial") || n == QLatin1String("visual") || n == QLatin1String("collision")) {
            section = n.toString().toStdString();
            if (link && section == "inertial")
                link->hasInertial = true;
        } else if (n == QLatin1String("origin")) {
            const Eigen::Vector3d xyz = triple(a.value(QLatin1String("xyz")));
            EXPECT_EQ(triple(a.value(QLatin1String("rpy"))), Eigen::Vector3d::Zero());
            if (joint)
                joint->origin = xyz;
            else if (link && section == "inertial")
                link->inertialOrigin = xyz;
            else if (link && section == "visual")
                link->visualOrigin = xyz;
            else if (link && section == "collision")
                link->collisionOrigin = xyz;
        } else if (n == QLatin1String("box") && link) {
            (section == "visual" ? link->visualSize : link->collisionSize) = triple(a.value(QLatin1String("size")));
        } else if (n == QLatin1String("mass") && link) {
            link->mass = a.value(QLatin1String("value")).toDouble();
        } else if (n == QLatin1String("inertia") && link) {
            link->ixx = a.value(QLatin1String("ixx")).toDouble();
            link->iyy = a.value(QLatin1String("iyy")).toDouble();
            link->izz = a.value(QLatin1String("izz")).toDouble();
            link->ixy = a.value(QLatin1String("ixy")).toDouble();
            link->ixz = a.value(QLatin1String("ixz")).toDouble();
            link->iyz = a.value(QLatin1String("iyz")).toDouble();
        } else if (joint && n == QLatin1String("parent")) {
            joint->parent = a.value(QLatin1String("link")).toString().toStdString();
        } else if (joint && n == QLatin1String("child")) {
            joint->child = a.value(QLatin1String("link")).toString().toStdString();
        } else if (joint && n == QLatin1String("axis")) {
            joint->axis = triple(a.value(QLatin1String("xyz")));
        } else if (joint && n == QLatin1String("limit")) {
            joint->lower = a.value(QLatin1String("lower")).toDouble();
            joint->upper = a.value(QLatin1String("upper")).toDouble();
            joint->effort = a.value(QLatin1String("effort")).toDouble();
            joint->velocity = a.value(QLatin1String("velocity")).toDouble();
        }
    }
    EXPECT_FALSE(xml.hasError()) << xml.errorString().toStdString();
    return urdf;
}

std::string halfName(const HalfBox &half)
{
    return "m" + std::to_string(half.moduleId) + (half.head ? "_head" : "_body");
}

// Shapes with docking loops, which URDF's tree cannot close.
const char *const kRing = "name: ring\n>v\n^<\n";
const char *const kBlock = "name: block\n>>>\n>>>\n";
const char *const kMixedBlock = "name: mixed\nE^\n^v\n";
// Module 1's head and body halves are tied by docks through the other three
// bodies: the simulator locks its hinge.
const char *const kLocked = "name: locked\n>^\nv>\n";

std::vector<Organism> allShapes()
{
    std::vector<Organism> shapes;
    for (const QString &file : exporttest::shippedRobots())
        shapes.push_back(robot(file));
    for (const char *text : {kRing, kBlock, kMixedBlock, kLocked})
        shapes.push_back(robotFromText(text));
    return shapes;
}

TEST(Urdf, EveryShippedRobotAndLoopShapePassesCheckUrdf)
{
    const QString checkUrdf = QStandardPaths::findExecutable(QStringLiteral("check_urdf"));
    if (checkUrdf.isEmpty())
        GTEST_SKIP() << "check_urdf not installed (Debian liburdfdom-tools)";
    QTemporaryDir dir;
    ASSERT_TRUE(dir.isValid());
    const std::vector<Organism> shapes = allShapes();
    ASSERT_GE(shapes.size(), 7u);
    for (const Organism &organism : shapes) {
        const QString path = dir.filePath(QString::fromStdString(organism.name()) + QStringLiteral(".urdf"));
        ASSERT_TRUE(exporttest::writeFile(path, organismToUrdf(organism)));
        const exporttest::Run result = exporttest::run(checkUrdf, {path});
        EXPECT_TRUE(result.exitedNormally);
        EXPECT_EQ(result.exitCode, 0) << organism.name() << ": " << result.err.toStdString() << result.out.toStdString();
        EXPECT_TRUE(result.out.contains("robot name is: " + QByteArray::fromStdString(organism.name())))
            << result.out.toStdString();
        EXPECT_TRUE(result.out.contains("root Link: base_link has 1 child(ren)")) << result.out.toStdString();
    }
}

TEST(Urdf, HasALinkPerHalfAJointPerHingeAndTheOrganismsMass)
{
    const SimConfig config;
    for (const Organism &organism : allShapes()) {
        SCOPED_TRACE(organism.name());
        const RobotModel model = buildRobotModel(organism, config.moduleSize);
        const Urdf urdf = parseUrdf(organismToUrdf(organism, config));
        const int m = organism.moduleCount();
        EXPECT_EQ(urdf.robotName, organism.name());
        // base_link + two halves per module; a tree over them has one joint fewer.
        EXPECT_EQ(urdf.links.size(), static_cast<std::size_t>(2 * m + 1));
        EXPECT_EQ(urdf.joints.size(), static_cast<std::size_t>(2 * m));

        int locked = 0;
        for (const HingeSpec &h : model.hinges)
            locked += h.locked ? 1 : 0;
        int revolute = 0, hingeJoints = 0;
        for (const UrdfJoint &j : urdf.joints) {
            revolute += j.type == "revolute" ? 1 : 0;
            if (j.name.ends_with("_hinge"))
                ++hingeJoints;
            if (j.type == "revolute") {
                EXPECT_DOUBLE_EQ(j.lower, -std::numbers::pi / 2);
                EXPECT_DOUBLE_EQ(j.upper, std::numbers::pi / 2);
                EXPECT_EQ(j.effort, config.torqueLimit);
                EXPECT_EQ(j.velocity, config.maxJointSpeed);
            } else {
                EXPECT_EQ(j.type, "fixed") << j.name;
            }
        }
        EXPECT_EQ(hingeJoints, m) << "every module's hinge is a joint named after it";
        EXPECT_EQ(revolute, m - locked) << "the hinges that move in the simulator move here";

        double total = 0;
        for (const auto &[name, link] : urdf.links) {
            if (name == "base_link") {
                EXPECT_FALSE(link.hasInertial);
                continue;
            }
            EXPECT_DOUBLE_EQ(link.mass, config.moduleMass / 2) << name;
            EXPECT_GT(link.ixx, 0);
            EXPECT_GT(link.iyy, 0);
            EXPECT_GT(link.izz, 0);
            EXPECT_EQ(link.ixy, 0);
            EXPECT_EQ(link.ixz, 0);
            EXPECT_EQ(link.iyz, 0);
            // Triangle inequality of a physical inertia tensor.
            EXPECT_LE(link.ixx, link.iyy + link.izz);
            total += link.mass;
        }
        EXPECT_NEAR(total, m * config.moduleMass, 1e-12);
    }
}

// Forward kinematics at the zero pose: every box lands where the simulator
// puts that half, with the simulator's size and inertia, and every hinge
// turns about the simulator's axis with the simulator's sign.
TEST(Urdf, DescribesTheBodiesTheSimulatorBuilds)
{
    SimConfig config;
    config.moduleSize = 0.08; // not the default, so nothing hides behind it
    config.moduleMass = 0.7;
    for (const Organism &organism : allShapes()) {
        SCOPED_TRACE(organism.name());
        const RobotModel model = buildRobotModel(organism, config.moduleSize);
        const Urdf urdf = parseUrdf(organismToUrdf(organism, config));

        std::map<std::string, Eigen::Vector3d> world{{"base_link", Eigen::Vector3d::Zero()}};
        std::map<std::string, int> parents;
        // Joints come parent first (breadth first from the root).
        for (const UrdfJoint &j : urdf.joints) {
            ASSERT_TRUE(world.contains(j.parent)) << j.name;
            ASSERT_FALSE(world.contains(j.child)) << j.name << ": a link with two parents";
            world[j.child] = world[j.parent] + j.origin;
        }
        ASSERT_EQ(world.size(), urdf.links.size()) << "every link is reached from base_link";

        for (const HalfBox &half : model.halves) {
            const std::string name = halfName(half);
            ASSERT_TRUE(urdf.links.contains(name)) << name;
            const UrdfLink &link = urdf.links.at(name);
            EXPECT_LT((world[name] + link.visualOrigin - half.centre).norm(), 1e-12) << name;
            EXPECT_LT((link.collisionOrigin - link.visualOrigin).norm(), 1e-15) << name;
            EXPECT_LT((link.inertialOrigin - link.visualOrigin).norm(), 1e-15) << name;
            EXPECT_LT((link.visualSize - half.size).norm(), 1e-15) << name;
            EXPECT_EQ(link.collisionSize, link.visualSize) << name;
            const Eigen::Vector3d s = half.size;
            EXPECT_NEAR(link.ixx, link.mass / 12 * (s.y() * s.y() + s.z() * s.z()), 1e-15);
            EXPECT_NEAR(link.izz, link.mass / 12 * (s.x() * s.x() + s.y() * s.y()), 1e-15);
        }
        for (const UrdfJoint &j : urdf.joints) {
            if (j.type != "revolute")
                continue;
            const int id = std::stoi(j.name.substr(1));
            const HingeSpec &hinge = model.hinges[static_cast<std::size_t>(id - 1)];
            const std::string body = "m" + std::to_string(id) + "_body", head = "m" + std::to_string(id) + "_head";
            ASSERT_TRUE((j.parent == body && j.child == head) || (j.parent == head && j.child == body)) << j.name;
            // The joint sits on the module centre, the simulator's anchor.
            EXPECT_LT((world[j.child] - hinge.anchor).norm(), 1e-12) << j.name;
            // Child turns relative to parent: with the head as parent the
            // body turns the other way, so the angle still means the module's.
            const Eigen::Vector3d expected = j.parent == body ? hinge.axis : Eigen::Vector3d(-hinge.axis);
            EXPECT_EQ(j.axis, expected) << j.name;
        }
    }
}

TEST(Urdf, NamesTheLoopClosingDocksItLeavesOut)
{
    const Urdf ring = parseUrdf(organismToUrdf(robotFromText(kRing)));
    // Four modules in a square: four docks close one loop; three make the tree.
    int docks = 0;
    for (const UrdfJoint &j : ring.joints)
        docks += j.name.starts_with("dock_") ? 1 : 0;
    EXPECT_EQ(docks, 3);
    EXPECT_NE(ring.comment.find("loop-closing docks are omitted"), std::string::npos) << ring.comment;
    EXPECT_NE(ring.comment.find("dock_3_4"), std::string::npos) << ring.comment;
    for (const UrdfJoint &j : ring.joints)
        EXPECT_NE(j.name, "dock_3_4");

    const Organism locked = robotFromText(kLocked);
    ASSERT_TRUE(buildRobotModel(locked, 0.1).hinges.front().locked);
    const Urdf lockedUrdf = parseUrdf(organismToUrdf(locked));
    for (const UrdfJoint &j : lockedUrdf.joints) {
        if (j.name == "m1_hinge") {
            EXPECT_EQ(j.type, "fixed");
        }
    }

    const Urdf snake = parseUrdf(organismToUrdf(robot(exporttest::kSourceDir + QStringLiteral("/robots/snake5.grid"))));
    EXPECT_NE(snake.comment.find("The dock graph is a tree"), std::string::npos) << snake.comment;
}

TEST(Urdf, RecordsWhatMadeItAndIsTheSameEveryTime)
{
    const Organism organism = robot(exporttest::kSourceDir + QStringLiteral("/robots/quadruped.grid"));
    const std::string text = organismToUrdf(organism);
    EXPECT_EQ(text, organismToUrdf(organism));
    const Urdf urdf = parseUrdf(text);
    EXPECT_NE(urdf.comment.find(std::string("loco ") + LOCO_VERSION), std::string::npos);
    EXPECT_NE(urdf.comment.find(organism.contentHash()), std::string::npos);
}

TEST(Urdf, EscapesTheRobotName)
{
    const Organism organism = robotFromText("name: a \"b\" & <c> -- d\n>>\n");
    const std::string text = organismToUrdf(organism);
    const Urdf urdf = parseUrdf(text);
    EXPECT_EQ(urdf.robotName, organism.name());
    EXPECT_EQ(urdf.comment.find("--", 1), std::string::npos) << urdf.comment;
}

} // namespace
} // namespace loco
