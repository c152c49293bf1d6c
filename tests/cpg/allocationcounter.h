// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

namespace loco::test {

// Global operator new calls so far in this process. The replacement lives in
// its own translation unit so GCC cannot inline its free() into call sites
// and then flag new/free as mismatched (-Wmismatched-new-delete).
long allocationCount();

} // namespace loco::test
