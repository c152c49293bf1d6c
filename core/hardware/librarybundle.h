// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "linkkey.h"
#include "messages.h"

#include "gait/gaitlibrary.h"
#include "organism/organism.h"

#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <vector>

namespace loco {

// A gait library as upload bytes (docs/protocol.md, "Gait libraries"): a
// versioned binary container of the library's gaits, signed under the
// robot's pairing key, uploaded like a gait (upload-begin/chunk/commit).
std::vector<std::uint8_t> encodeLibraryBundle(const GaitLibrary &library, const std::optional<LinkKey> &key);
// Whether upload bytes are a library bundle (its magic) rather than a gait.
bool isLibraryBundle(std::span<const std::uint8_t> bytes);

struct BundleRefusal
{
    NackReason reason = NackReason::BadGait;
    std::string message;
};
// The library in `bytes`, checked: version, sizes, every gait for
// `organism`, and the signature under `key` (a robot without a key takes
// unsigned bundles, as it takes unsigned frames).
Result<GaitLibrary, BundleRefusal> decodeLibraryBundle(std::span<const std::uint8_t> bytes, const Organism &organism,
                                                       const std::optional<LinkKey> &key);

} // namespace loco
