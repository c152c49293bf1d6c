// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <Eigen/Core>

#include <optional>
#include <string_view>
#include <vector>

namespace loco {

// What a gait is scored for (docs/simulation.md gives the formulas).
enum class Task { Forward, Backward, RotateLeft, RotateRight };

std::string_view taskName(Task task); // "forward", "backward", "rotate-left", "rotate-right"
std::optional<Task> taskFromName(std::string_view name); // also accepts "move-forward"

// Weights of Eq. 4.1: a rewards displacement, b penalises heading change
// (and, for the rotate tasks, the reverse: b rewards turning, a penalises
// drifting away).
struct FitnessWeights
{
    double a = 1.0;
    double b = 2.0;
    bool operator==(const FitnessWeights &) const = default;
};

// How the organism moved between the start and the end of the gait, in
// metres: what a person reads. Fitness converts to module lengths.
struct Motion
{
    double dx = 0;            // m, mean over modules of x' − x
    double dy = 0;            // m, mean over modules of y' − y
    double dheading = 0;      // rad, unwrapped, counter-clockwise positive
};

Motion measureMotion(const std::vector<Eigen::Vector3d> &start, const std::vector<Eigen::Vector3d> &end,
                     double headingChange);

// The unit fitness counts distance in. Eq. 4.1's distance is in module
// lengths (docs/simulation.md, "Fitness units": the thesis's figures read
// that way); gaits and results of format 1 counted metres.
enum class FitnessUnit { ModuleLengths, Metres };

// With d = distance / moduleLength (module lengths, the thesis's unit):
// Forward (Eq. 4.1):   a·dx − b·|dheading|
// Backward:            −a·dx − b·|dheading|
// Rotate-left:         b·dheading − a·√(dx² + dy²)
// Rotate-right:        −b·dheading − a·√(dx² + dy²)
// `moduleLength` is the cube edge in metres (SimConfig::moduleSize).
double taskFitness(Task task, const Motion &motion, const FitnessWeights &weights, double moduleLength);

// The fitness of an evaluation the plausibility guard stopped.
inline constexpr double kUnstableFitness = -10.0;

} // namespace loco
