// SPDX-License-Identifier: GPL-3.0-or-later
#include "frame.h"

#include "crc32.h"
#include "messagetraits.h"

#include <algorithm>

namespace loco {

namespace {

void put32(std::vector<std::uint8_t> &out, std::uint32_t v)
{
    for (int i = 0; i < 4; ++i)
        out.push_back(static_cast<std::uint8_t>(v >> (8 * i)));
}

} // namespace

const MessageTraits *messageTraits(std::uint8_t code)
{
    for (const MessageTraits &t : kMessageTraits) {
        if (static_cast<std::uint8_t>(t.type) == code)
            return &t;
    }
    return nullptr;
}

bool isKnownMessageType(std::uint8_t code)
{
    return messageTraits(code) != nullptr;
}

const char *messageTypeName(MessageType type)
{
    const MessageTraits *t = messageTraits(static_cast<std::uint8_t>(type));
    return t ? t->name : "unknown";
}

std::array<std::uint8_t, 16> frameHeaderBytes(const Frame &frame)
{
    const std::size_t length = std::min(frame.payload.size(), protocol::kMaxPayload);
    const bool signedFrame = frame.isSigned && frame.version != protocol::kOldVersion;
    std::vector<std::uint8_t> out(std::begin(protocol::kMagic), std::end(protocol::kMagic));
    out.push_back(frame.version);
    out.push_back(frame.type);
    const std::uint16_t flags = signedFrame ? protocol::kSignedFlag : 0;
    out.push_back(static_cast<std::uint8_t>(flags));
    out.push_back(static_cast<std::uint8_t>(flags >> 8));
    put32(out, frame.seq);
    put32(out, static_cast<std::uint32_t>(length));
    std::array<std::uint8_t, 16> header{};
    std::copy(out.begin(), out.end(), header.begin());
    return header;
}

std::vector<std::uint8_t> encodeFrame(const Frame &frame)
{
    const std::size_t length = std::min(frame.payload.size(), protocol::kMaxPayload);
    const bool signedFrame = frame.isSigned && frame.version != protocol::kOldVersion;
    std::vector<std::uint8_t> out;
    out.reserve(protocol::kHeaderSize + length + protocol::kAuthSize + protocol::kTrailerSize);
    const auto header = frameHeaderBytes(frame);
    out.insert(out.end(), header.begin(), header.end());
    put32(out, crc32(std::span(out.data(), 16)));
    out.insert(out.end(), frame.payload.begin(), frame.payload.begin() + static_cast<std::ptrdiff_t>(length));
    if (signedFrame) {
        put32(out, static_cast<std::uint32_t>(frame.counter));
        put32(out, static_cast<std::uint32_t>(frame.counter >> 32));
        out.insert(out.end(), frame.mac.begin(), frame.mac.end());
    }
    put32(out, crc32(std::span(out.data(), out.size())));
    return out;
}

} // namespace loco
