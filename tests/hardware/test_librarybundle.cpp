// SPDX-License-Identifier: GPL-3.0-or-later
// The gait library upload container: what a robot takes and what it
// refuses (unsigned on a paired robot, wrongly signed, wrongly sized, for
// another organism, not sine).
#include "hardware/librarybundle.h"
#include "librarytestsupport.h"

#include "cpg/travellingwave.h"
#include "organism/gridfile.h"

#include <gtest/gtest.h>

#include <cstring>

using namespace loco;
using namespace loco::librarytest;

namespace {

// Its gaits step the phase by 0.5 rad per module.
Gait sine(const Organism &o, double f, double a)
{
    return librarytest::sine(o, f, a, 0.5);
}

FailureScenario stuck(int module, double angle)
{
    FailureScenario s;
    s.set(module, ModuleFailure{ModuleHealth::Stuck, angle});
    return s;
}

GaitLibrary library(const Organism &o)
{
    GaitLibrary lib;
    lib.organismName = o.name();
    lib.organismHash = o.contentHash();
    lib.moduleCount = o.moduleCount();
    lib.entries.push_back({FailureScenario{}, sine(o, 0.5, 0.6), 3.1, 2.5});
    lib.entries.push_back({stuck(2, 0), sine(o, 0.6, 0.4), 2.4, 2.2});
    FailureScenario limp;
    limp.set(4, ModuleFailure{ModuleHealth::Limp, 0});
    lib.entries.push_back({limp, sine(o, 0.7, 0.5), std::nullopt, std::nullopt});
    lib.robust = sine(o, 0.55, 0.45);
    return lib;
}

LinkKey key(char digit)
{
    return *LinkKey::fromText(QString(64, QLatin1Char(digit)));
}

void putU32(std::vector<std::uint8_t> &b, std::size_t at, std::uint32_t v)
{
    for (int i = 0; i < 4; ++i)
        b[at + std::size_t(i)] = std::uint8_t(v >> (8 * i));
}

// Where the first entry's gait length sits: header, hash, name, count, scenario text.
std::size_t firstGaitLengthAt(const Organism &o)
{
    return 8 + 2 + 2 + 32 + 2 + o.name().size() + 2 + 2 + 0;
}

} // namespace

TEST(LibraryBundle, RoundTripsEveryGaitAndScenario)
{
    const Organism o = robot("snake5");
    const GaitLibrary lib = library(o);
    for (const std::optional<LinkKey> &k : {std::optional<LinkKey>{}, std::optional<LinkKey>{key('3')}}) {
        const auto bytes = encodeLibraryBundle(lib, k);
        EXPECT_TRUE(isLibraryBundle(bytes));
        const auto back = decodeLibraryBundle(bytes, o, k);
        ASSERT_TRUE(back) << back.error().message;
        EXPECT_EQ(back->organismHash, o.contentHash());
        EXPECT_EQ(back->organismName, o.name());
        ASSERT_EQ(back->entries.size(), lib.entries.size());
        for (std::size_t i = 0; i < lib.entries.size(); ++i) {
            EXPECT_EQ(back->entries[i].scenario, lib.entries[i].scenario);
            EXPECT_EQ(back->entries[i].gait.parameters, lib.entries[i].gait.parameters);
        }
        ASSERT_TRUE(back->robust);
        EXPECT_EQ(back->robust->parameters, lib.robust->parameters);
    }
    // A gait's JSON is no bundle.
    const std::string json = gaitToJson(lib.robust.value());
    EXPECT_FALSE(isLibraryBundle(std::span(reinterpret_cast<const std::uint8_t *>(json.data()), json.size())));
}

TEST(LibraryBundle, APairedRobotRefusesUnsignedAndWronglySignedBundles)
{
    const Organism o = robot("snake5");
    const GaitLibrary lib = library(o);
    const auto unsignedBytes = encodeLibraryBundle(lib, std::nullopt);
    const auto r1 = decodeLibraryBundle(unsignedBytes, o, key('3'));
    ASSERT_FALSE(r1);
    EXPECT_EQ(r1.error().reason, NackReason::SignatureRequired);

    const auto r2 = decodeLibraryBundle(encodeLibraryBundle(lib, key('4')), o, key('3'));
    ASSERT_FALSE(r2);
    EXPECT_EQ(r2.error().reason, NackReason::BadSignature);

    // One byte of a gait changed after signing.
    auto tampered = encodeLibraryBundle(lib, key('3'));
    tampered[tampered.size() / 2] ^= 1;
    const auto r3 = decodeLibraryBundle(tampered, o, key('3'));
    ASSERT_FALSE(r3);
    EXPECT_EQ(r3.error().reason, NackReason::BadSignature);

    // An unpaired robot takes both, as it takes unsigned frames.
    EXPECT_TRUE(decodeLibraryBundle(unsignedBytes, o, std::nullopt));
    EXPECT_TRUE(decodeLibraryBundle(encodeLibraryBundle(lib, key('4')), o, std::nullopt));
}

TEST(LibraryBundle, RefusesSizesThatDisagreeSayingWhatWasExpected)
{
    const Organism o = robot("snake5");
    const auto good = encodeLibraryBundle(library(o), std::nullopt);
    const std::size_t at = firstGaitLengthAt(o);

    auto longer = good; // the first gait claims more bytes than the bundle has
    putU32(longer, at, 900000);
    auto r = decodeLibraryBundle(longer, o, std::nullopt);
    ASSERT_FALSE(r);
    EXPECT_EQ(r.error().reason, NackReason::Malformed);
    EXPECT_NE(r.error().message.find("entry 1 of 3 gait"), std::string::npos) << r.error().message;
    EXPECT_NE(r.error().message.find("needs 900000 bytes"), std::string::npos) << r.error().message;

    auto count = good; // more entries declared than there are
    const std::size_t countAt = 8 + 2 + 2 + 32 + 2 + o.name().size();
    count[countAt] = 7;
    r = decodeLibraryBundle(count, o, std::nullopt);
    ASSERT_FALSE(r);
    EXPECT_EQ(r.error().reason, NackReason::Malformed);
    EXPECT_NE(r.error().message.find("of 7"), std::string::npos) << r.error().message;

    auto tooMany = good;
    tooMany[countAt] = 0xff;
    tooMany[countAt + 1] = 0xff;
    r = decodeLibraryBundle(tooMany, o, std::nullopt);
    ASSERT_FALSE(r);
    EXPECT_NE(r.error().message.find("65535 entries declared; at most 1024"), std::string::npos) << r.error().message;

    auto trailing = good; // bytes between the robust gait and the signature
    trailing.insert(trailing.end() - 32, {1, 2, 3});
    r = decodeLibraryBundle(trailing, o, std::nullopt);
    ASSERT_FALSE(r);
    EXPECT_NE(r.error().message.find("3 bytes after the last gait"), std::string::npos) << r.error().message;

    auto truncated = good;
    truncated.resize(40);
    r = decodeLibraryBundle(truncated, o, std::nullopt);
    ASSERT_FALSE(r);
    EXPECT_EQ(r.error().reason, NackReason::Malformed);

    std::vector<std::uint8_t> huge(protocol::kMaxGaitBytes + 1, 0);
    std::memcpy(huge.data(), good.data(), 12);
    r = decodeLibraryBundle(huge, o, std::nullopt);
    ASSERT_FALSE(r);
    EXPECT_EQ(r.error().reason, NackReason::PayloadTooLarge);

    auto version = good;
    version[8] = 9;
    r = decodeLibraryBundle(version, o, std::nullopt);
    ASSERT_FALSE(r);
    EXPECT_EQ(r.error().reason, NackReason::UnsupportedVersion);
}

TEST(LibraryBundle, RefusesABundleOrAGaitForAnotherOrganismNamingBoth)
{
    const Organism snake5 = robot("snake5");
    const Organism snake4 = robot("snake4");
    auto r = decodeLibraryBundle(encodeLibraryBundle(library(snake5), std::nullopt), snake4, std::nullopt);
    ASSERT_FALSE(r);
    EXPECT_EQ(r.error().reason, NackReason::OrganismMismatch);
    EXPECT_NE(r.error().message.find(snake5.name()), std::string::npos) << r.error().message;
    EXPECT_NE(r.error().message.find(snake4.name()), std::string::npos) << r.error().message;

    // The bundle says snake4 but one entry's gait was made for snake5.
    GaitLibrary mixed = library(snake4);
    mixed.entries[1].gait = sine(snake5, 0.5, 0.5);
    r = decodeLibraryBundle(encodeLibraryBundle(mixed, std::nullopt), snake4, std::nullopt);
    ASSERT_FALSE(r);
    EXPECT_EQ(r.error().reason, NackReason::OrganismMismatch);
    EXPECT_NE(r.error().message.find("entry 2 of 3"), std::string::npos) << r.error().message;
}

TEST(LibraryBundle, RefusesCoupledCpgsAndRepeatedScenarios)
{
    const Organism o = robot("snake5");
    GaitLibrary coupled = library(o);
    const auto cpg = travellingWave(CpgKind::Nonlinear, o.moduleCount(), -3, 0.6, 0.2);
    coupled.robust = gaitFor(o, CpgKind::Nonlinear, cpg);
    auto r = decodeLibraryBundle(encodeLibraryBundle(coupled, std::nullopt), o, std::nullopt);
    ASSERT_FALSE(r);
    EXPECT_EQ(r.error().reason, NackReason::BadGait);
    EXPECT_NE(r.error().message.find("sine"), std::string::npos) << r.error().message;

    GaitLibrary twice = library(o);
    twice.entries.push_back(twice.entries[1]);
    r = decodeLibraryBundle(encodeLibraryBundle(twice, std::nullopt), o, std::nullopt);
    ASSERT_FALSE(r);
    EXPECT_NE(r.error().message.find("repeats the scenario \"2:stuck=0\""), std::string::npos) << r.error().message;
}
