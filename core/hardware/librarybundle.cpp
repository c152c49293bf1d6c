// SPDX-License-Identifier: GPL-3.0-or-later
#include "librarybundle.h"

#include "cpg/cpg.h"

#include <algorithm>
#include <cstring>

namespace loco {

namespace {

// The layout (docs/protocol.md, "Gait libraries"), all integers little-endian:
//   magic "LOCOLIB1"(8) | version u16 | flags u16 (bit 0: signed)
//   organism hash (32, raw) | organism name (u16 length + text)
//   entry count u16 | per entry: scenario (u16 length + text), gait JSON (u32 length + bytes)
//   robust: u8 0/1, then when 1 its gait JSON (u32 length + bytes)
//   signature (32): HMAC-SHA256 under the pairing key of every byte before it; zero when unsigned.
// A gait upload is JSON and starts with '{' (or whitespace), never with this magic.
constexpr std::array<std::uint8_t, 8> kMagic{'L', 'O', 'C', 'O', 'L', 'I', 'B', '1'};
constexpr std::uint16_t kVersion = 1;
constexpr std::uint16_t kFlagSigned = 1;
constexpr std::size_t kSignatureSize = 32;
// Every single failure of 64 modules in three modes is 192 scenarios; pairs
// of a few modes on a small robot stay below this too. More than that would
// not fit kMaxGaitBytes anyway (a gait's JSON is a few kB).
constexpr std::size_t kMaxEntries = 1024;

void putUint(std::vector<std::uint8_t> &out, std::uint64_t v, int n)
{
    for (int i = 0; i < n; ++i)
        out.push_back(static_cast<std::uint8_t>(v >> (8 * i)));
}

void putBytes(std::vector<std::uint8_t> &out, std::string_view s)
{
    out.insert(out.end(), s.begin(), s.end());
}

// Reads the container, saying at the first size that disagrees what it expected.
class BundleReader
{
public:
    explicit BundleReader(std::span<const std::uint8_t> bytes) : m_bytes(bytes) {}

    std::optional<std::uint64_t> uint(int n, const char *what)
    {
        if (!need(std::size_t(n), what))
            return std::nullopt;
        std::uint64_t v = 0;
        for (int i = 0; i < n; ++i)
            v |= std::uint64_t(m_bytes[m_at + std::size_t(i)]) << (8 * i);
        m_at += std::size_t(n);
        return v;
    }
    std::optional<std::string> text(int lengthBytes, std::size_t limit, const std::string &what)
    {
        const auto n = uint(lengthBytes, (what + " length").c_str());
        if (!n)
            return std::nullopt;
        if (*n > limit) {
            m_error = what + " declares " + std::to_string(*n) + " bytes; at most " + std::to_string(limit) + " allowed";
            return std::nullopt;
        }
        if (!need(std::size_t(*n), what.c_str()))
            return std::nullopt;
        std::string s(reinterpret_cast<const char *>(m_bytes.data() + m_at), std::size_t(*n));
        m_at += std::size_t(*n);
        return s;
    }
    std::size_t at() const { return m_at; }
    const std::string &error() const { return m_error; }

private:
    bool need(std::size_t n, const char *what)
    {
        if (m_bytes.size() - m_at >= n)
            return true;
        m_error = std::string(what) + " at byte " + std::to_string(m_at) + " needs " + std::to_string(n) +
                  " bytes; the bundle has " + std::to_string(m_bytes.size() - m_at) + " left before its signature";
        return false;
    }
    std::span<const std::uint8_t> m_bytes;
    std::size_t m_at = 0;
    std::string m_error;
};

BundleRefusal refusal(NackReason reason, std::string message)
{
    return BundleRefusal{reason, "library bundle: " + std::move(message)};
}

// One gait of the bundle, checked as a committed gait is (robotsession.cpp),
// plus sine: the robot plays a library by itself, on its own oscillators.
Result<Gait, BundleRefusal> readGait(std::string_view json, const std::string &what, const Organism &organism)
{
    auto gait = gaitFromJson(json, what);
    if (!gait)
        return refusal(NackReason::BadGait, gait.error().toString());
    if (auto matches = checkGaitMatches(*gait, organism, what); !matches)
        return refusal(NackReason::OrganismMismatch, what + ": " + matches.error().message);
    if (gait->kind != CpgKind::Sine)
        return refusal(NackReason::BadGait, what + " is a " + std::string(cpgKindName(gait->kind)) +
                                                " CPG; the robot switches among sine oscillators on board only");
    if (!makeCpg(gait->kind, gait->moduleCount, gait->parameters))
        return refusal(NackReason::BadGait, what + ": its parameters do not make a CPG");
    return std::move(*gait);
}

} // namespace

std::vector<std::uint8_t> encodeLibraryBundle(const GaitLibrary &library, const std::optional<LinkKey> &key)
{
    std::vector<std::uint8_t> out(kMagic.begin(), kMagic.end());
    putUint(out, kVersion, 2);
    putUint(out, key ? kFlagSigned : 0, 2);
    const auto hash = sha256FromHex(library.organismHash);
    const Sha256 raw = hash ? *hash : Sha256{};
    out.insert(out.end(), raw.begin(), raw.end());
    const std::string name = library.organismName.substr(0, protocol::kMaxText);
    putUint(out, name.size(), 2);
    putBytes(out, name);
    putUint(out, library.entries.size(), 2);
    for (const GaitLibraryEntry &e : library.entries) {
        const std::string scenario = e.scenario.toString();
        putUint(out, scenario.size(), 2);
        putBytes(out, scenario);
        const std::string json = gaitToJson(e.gait);
        putUint(out, json.size(), 4);
        putBytes(out, json);
    }
    putUint(out, library.robust ? 1 : 0, 1);
    if (library.robust) {
        const std::string json = gaitToJson(*library.robust);
        putUint(out, json.size(), 4);
        putBytes(out, json);
    }
    const std::array<std::uint8_t, kSignatureSize> signature =
        key ? key->hmacSha256(out) : std::array<std::uint8_t, kSignatureSize>{};
    out.insert(out.end(), signature.begin(), signature.end());
    return out;
}

bool isLibraryBundle(std::span<const std::uint8_t> bytes)
{
    return bytes.size() >= kMagic.size() && std::equal(kMagic.begin(), kMagic.end(), bytes.begin());
}

Result<GaitLibrary, BundleRefusal> decodeLibraryBundle(std::span<const std::uint8_t> bytes, const Organism &organism,
                                                       const std::optional<LinkKey> &key)
{
    if (!isLibraryBundle(bytes))
        return refusal(NackReason::BadGait, "no library bundle (its first bytes are not LOCOLIB1)");
    if (bytes.size() > protocol::kMaxGaitBytes)
        return refusal(NackReason::PayloadTooLarge, std::to_string(bytes.size()) + " bytes; at most " +
                                                        std::to_string(protocol::kMaxGaitBytes) + " allowed");
    constexpr std::size_t kHeader = kMagic.size() + 2 + 2;
    if (bytes.size() < kHeader + kSignatureSize)
        return refusal(NackReason::Malformed, std::to_string(bytes.size()) + " bytes; a bundle has at least " +
                                                  std::to_string(kHeader + kSignatureSize));
    const std::uint16_t version = std::uint16_t(bytes[8] | (bytes[9] << 8));
    if (version != kVersion)
        return refusal(NackReason::UnsupportedVersion, "format version " + std::to_string(version) +
                                                           "; this robot reads version " + std::to_string(kVersion));
    const std::uint16_t flags = std::uint16_t(bytes[10] | (bytes[11] << 8));
    const auto body = bytes.first(bytes.size() - kSignatureSize);
    const auto signature = bytes.last(kSignatureSize);
    // The signature first: nothing an unknown sender wrote is parsed further.
    if (key) {
        if (!(flags & kFlagSigned))
            return refusal(NackReason::SignatureRequired,
                           "unsigned, and this robot is paired: push it from a paired studio (loco pair)");
        const auto expected = key->hmacSha256(body);
        std::uint8_t difference = 0;
        for (std::size_t i = 0; i < kSignatureSize; ++i)
            difference |= std::uint8_t(expected[i] ^ signature[i]);
        if (difference != 0)
            return refusal(NackReason::BadSignature, "signed under another key, or changed after signing");
    }

    BundleReader r(body);
    (void)r.uint(8, "magic");
    (void)r.uint(2, "version");
    (void)r.uint(2, "flags");
    const auto malformed = [&r] { return refusal(NackReason::Malformed, r.error()); };
    Sha256 hash{};
    for (std::uint8_t &b : hash) {
        const auto v = r.uint(1, "organism hash");
        if (!v)
            return malformed();
        b = std::uint8_t(*v);
    }
    const auto name = r.text(2, protocol::kMaxText, "organism name");
    if (!name)
        return malformed();
    if (toHex(hash) != organism.contentHash())
        return refusal(NackReason::OrganismMismatch, "made for " + (name->empty() ? std::string("an organism") : *name) +
                                                         " (hash " + toHex(hash).substr(0, 12) + "), this robot is " +
                                                         organism.name() + " (hash " +
                                                         organism.contentHash().substr(0, 12) + ")");
    const auto count = r.uint(2, "entry count");
    if (!count)
        return malformed();
    if (*count > kMaxEntries)
        return refusal(NackReason::Malformed,
                       std::to_string(*count) + " entries declared; at most " + std::to_string(kMaxEntries) + " allowed");

    GaitLibrary library;
    library.organismName = *name;
    library.organismHash = organism.contentHash();
    library.moduleCount = organism.moduleCount();
    for (std::size_t i = 0; i < *count; ++i) {
        const std::string what = "entry " + std::to_string(i + 1) + " of " + std::to_string(*count);
        const auto scenarioText = r.text(2, protocol::kMaxText, what + " scenario");
        if (!scenarioText)
            return malformed();
        const auto json = r.text(4, protocol::kMaxGaitBytes, what + " gait");
        if (!json)
            return malformed();
        auto scenario = FailureScenario::parse(*scenarioText, organism.moduleCount());
        if (!scenario)
            return refusal(NackReason::BadGait, what + " scenario \"" + *scenarioText + "\": " + scenario.error().message);
        if (library.find(*scenario))
            return refusal(NackReason::BadGait, what + " repeats the scenario \"" + *scenarioText + "\"");
        auto gait = readGait(*json, what + " (" + (scenarioText->empty() ? "healthy" : *scenarioText) + ")", organism);
        if (!gait)
            return gait.error();
        library.entries.push_back(GaitLibraryEntry{std::move(*scenario), std::move(*gait), std::nullopt, std::nullopt});
    }
    const auto hasRobust = r.uint(1, "robust flag");
    if (!hasRobust)
        return malformed();
    if (*hasRobust > 1)
        return refusal(NackReason::Malformed, "robust flag " + std::to_string(*hasRobust) + "; expected 0 or 1");
    if (*hasRobust == 1) {
        const auto json = r.text(4, protocol::kMaxGaitBytes, "robust gait");
        if (!json)
            return malformed();
        auto gait = readGait(*json, "robust gait", organism);
        if (!gait)
            return gait.error();
        library.robust = std::move(*gait);
    }
    if (r.at() != body.size())
        return refusal(NackReason::Malformed, std::to_string(body.size() - r.at()) +
                                                  " bytes after the last gait; expected the signature to follow it");
    if (library.entries.empty() && !library.robust)
        return refusal(NackReason::NoGait, "no entry and no robust gait: nothing to play");
    return library;
}

} // namespace loco
