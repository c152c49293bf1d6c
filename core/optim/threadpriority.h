// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

namespace loco {

// How the threads that evaluate gaits are scheduled. The studio evaluates in
// the background: the GUI and the live view's threads always win the CPU
// and the evaluations run on what they leave. The command line evaluates at
// normal priority. Results do not depend on it.
enum class ThreadPriority { Normal, Background };

// Gives the calling thread, and only it, the lowest scheduling priority
// (Linux: nice 19 for this thread). Cannot be undone without privileges, so
// only for threads that end with their work. False if the system refused.
bool lowerThisThreadPriority();

} // namespace loco
