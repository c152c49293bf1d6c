// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <array>
#include <optional>
#include <string_view>

namespace loco {

// A compass direction in the ground plane, seen from above: East is +x
// (forward), North is +y (towards the first grid row).
enum class Direction { East, North, West, South };

inline constexpr std::array<Direction, 4> kAllDirections{Direction::East, Direction::North,
                                                         Direction::West, Direction::South};

Direction opposite(Direction d);
// Unit step in grid cells: column grows towards East, row grows towards South.
int columnStep(Direction d);
int rowStep(Direction d);
std::string_view directionName(Direction d);

// Pitch hinges have a horizontal axis; yaw hinges a vertical one.
enum class HingeKind { Pitch, Yaw };

// How a module sits in its cell. A module is two halves on one hinge: the
// head half carries the docking face towards `head`, the body half the other
// three side faces. The hinge axis follows from head and kind (see hingeAxis).
struct Orientation
{
    Direction head = Direction::East;
    HingeKind kind = HingeKind::Pitch;

    bool operator==(const Orientation &) const = default;
};

struct Axis
{
    int x = 0, y = 0, z = 0;
    bool operator==(const Axis &) const = default;
};

// The grid character of an orientation ('>' '<' '^' 'v' for pitch, 'E' 'W'
// 'N' 'S' for yaw), and back; nullopt for a character that is no module.
char orientationChar(Orientation o);
std::optional<Orientation> orientationFromChar(char c);

// Positive hinge angle turns the head half about this axis (right-hand rule)
// relative to the body half: pitch lifts the head up, yaw turns it
// counter-clockwise seen from above.
Axis hingeAxis(Orientation o);
std::string_view axisName(Axis a); // "+x", "-y", "+z", ...
std::string_view kindName(HingeKind k);

} // namespace loco
