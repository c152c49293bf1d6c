// SPDX-License-Identifier: GPL-3.0-or-later
#include "orientation.h"

namespace loco {

Direction opposite(Direction d)
{
    switch (d) {
    case Direction::East: return Direction::West;
    case Direction::North: return Direction::South;
    case Direction::West: return Direction::East;
    case Direction::South: return Direction::North;
    }
    return Direction::East;
}

int columnStep(Direction d)
{
    return d == Direction::East ? 1 : d == Direction::West ? -1 : 0;
}

int rowStep(Direction d)
{
    return d == Direction::South ? 1 : d == Direction::North ? -1 : 0;
}

std::string_view directionName(Direction d)
{
    switch (d) {
    case Direction::East: return "east";
    case Direction::North: return "north";
    case Direction::West: return "west";
    case Direction::South: return "south";
    }
    return "east";
}

namespace {
struct CharEntry
{
    char c;
    Orientation o;
};
constexpr std::array<CharEntry, 8> kAlphabet{{
    {'>', {Direction::East, HingeKind::Pitch}},
    {'^', {Direction::North, HingeKind::Pitch}},
    {'<', {Direction::West, HingeKind::Pitch}},
    {'v', {Direction::South, HingeKind::Pitch}},
    {'E', {Direction::East, HingeKind::Yaw}},
    {'N', {Direction::North, HingeKind::Yaw}},
    {'W', {Direction::West, HingeKind::Yaw}},
    {'S', {Direction::South, HingeKind::Yaw}},
}};
} // namespace

char orientationChar(Orientation o)
{
    for (const auto &entry : kAlphabet)
        if (entry.o == o)
            return entry.c;
    return '?';
}

std::optional<Orientation> orientationFromChar(char c)
{
    for (const auto &entry : kAlphabet)
        if (entry.c == c)
            return entry.o;
    return std::nullopt;
}

Axis hingeAxis(Orientation o)
{
    if (o.kind == HingeKind::Yaw)
        return {0, 0, 1};
    // head × z: lifting the head half is a positive rotation about this axis.
    switch (o.head) {
    case Direction::East: return {0, -1, 0};
    case Direction::North: return {1, 0, 0};
    case Direction::West: return {0, 1, 0};
    case Direction::South: return {-1, 0, 0};
    }
    return {0, -1, 0};
}

std::string_view axisName(Axis a)
{
    if (a.x > 0) return "+x";
    if (a.x < 0) return "-x";
    if (a.y > 0) return "+y";
    if (a.y < 0) return "-y";
    if (a.z > 0) return "+z";
    return "-z";
}

std::string_view kindName(HingeKind k)
{
    return k == HingeKind::Pitch ? "pitch" : "yaw";
}

} // namespace loco
