// SPDX-License-Identifier: GPL-3.0-or-later
#include "organism/gridfile.h"
#include "organism/gridlimits.h"
#include "organism/gridparser.h"
#include "organism/gridvalidator.h"

#include <QDir>
#include <QFile>
#include <QTemporaryDir>

#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <string>
#include <vector>

namespace loco {
namespace {

using Lines = std::vector<std::string>;

const std::string kExpected =
    "; expected a module (> < ^ v E W N S), '.' or ' ' for an empty cell, or '#'";

Lines messages(const Errors &errors)
{
    Lines lines;
    for (const Error &e : errors)
        lines.push_back(e.toString());
    return lines;
}

Lines errorsOf(std::string_view text)
{
    return messages(parseGrid(text, "t.grid").errors);
}

std::string repeat(std::string_view s, int n)
{
    std::string out;
    for (int i = 0; i < n; ++i)
        out += s;
    return out;
}

void writeFile(const QString &path, const std::string &bytes)
{
    QFile file(path);
    ASSERT_TRUE(file.open(QIODevice::WriteOnly)) << path.toStdString();
    ASSERT_EQ(file.write(bytes.data(), static_cast<qint64>(bytes.size())), static_cast<qint64>(bytes.size()));
}

TEST(GridValidation, UnknownCharacter)
{
    EXPECT_EQ(errorsOf(">>x>\n"), Lines{"t.grid:1:3: unknown character 'x'" + kExpected});
    EXPECT_EQ(errorsOf("name: n\n>e\n"), Lines{"t.grid:2:2: unknown character 'e'" + kExpected});
    EXPECT_EQ(errorsOf("\xC3\xA9>x\n"),
              (Lines{"t.grid:1:1: unknown character '\xC3\xA9' (U+00E9)" + kExpected,
                     "t.grid:1:3: unknown character 'x'" + kExpected}));
    EXPECT_EQ(errorsOf(">\xF0\x9F\xA6\x8E\n"),
              Lines{"t.grid:1:2: unknown character '\xF0\x9F\xA6\x8E' (U+1F98E)" + kExpected});
    EXPECT_EQ(errorsOf(">\xC2\xA0>\n"),
              Lines{"t.grid:1:2: unknown character '\xC2\xA0' (U+00A0)" + kExpected});
    EXPECT_EQ(errorsOf(">\x01\n"), Lines{"t.grid:1:2: unknown character control character U+0001" + kExpected});
    EXPECT_EQ(errorsOf(">\x7F\n"), Lines{"t.grid:1:2: unknown character control character U+007F" + kExpected});
    EXPECT_EQ(errorsOf(">\xC2\x85\n"),
              Lines{"t.grid:1:2: unknown character control character U+0085" + kExpected});
    EXPECT_EQ(errorsOf(">\r>\n"), Lines{"t.grid:1:2: unknown character control character U+000D" + kExpected});
    EXPECT_EQ(errorsOf(std::string(">\0>\n", 4)),
              Lines{"t.grid:1:2: unknown character control character U+0000" + kExpected});
}

TEST(GridValidation, NonUtf8Byte)
{
    EXPECT_EQ(errorsOf(">\xFF>\n"), Lines{"t.grid:1:2: unknown character byte 0xFF (not UTF-8)" + kExpected});
    EXPECT_EQ(errorsOf(">\xE2\x82\n"),
              (Lines{"t.grid:1:2: unknown character byte 0xE2 (not UTF-8)" + kExpected,
                     "t.grid:1:3: unknown character byte 0x82 (not UTF-8)" + kExpected}));
    EXPECT_EQ(errorsOf(">\xC0\xBE\n"),
              (Lines{"t.grid:1:2: unknown character byte 0xC0 (not UTF-8)" + kExpected,
                     "t.grid:1:3: unknown character byte 0xBE (not UTF-8)" + kExpected}));
    // An overlong encoding of '>' is no module.
    EXPECT_EQ(errorsOf(">\xE0\x80\xBE\n"),
              (Lines{"t.grid:1:2: unknown character byte 0xE0 (not UTF-8)" + kExpected,
                     "t.grid:1:3: unknown character byte 0x80 (not UTF-8)" + kExpected,
                     "t.grid:1:4: unknown character byte 0xBE (not UTF-8)" + kExpected}));
    EXPECT_EQ(errorsOf(">\xED\xA0\x80\n").front(),
              "t.grid:1:2: unknown character byte 0xED (not UTF-8)" + kExpected);
    EXPECT_EQ(errorsOf(">\xF4\x90\x80\x80\n").front(),
              "t.grid:1:2: unknown character byte 0xF4 (not UTF-8)" + kExpected);
    EXPECT_EQ(errorsOf("name: ok\xFF\n>>\n"),
              Lines{"t.grid:1:9: malformed header: 'name' contains byte 0xFF (not UTF-8)"});
    EXPECT_EQ(errorsOf("name: \xC3\xA9\xC3\xA9\xFF\n>>\n"),
              Lines{"t.grid:1:9: malformed header: 'name' contains byte 0xFF (not UTF-8)"});
    EXPECT_EQ(errorsOf("name: \xE0\x81\x81\n>>\n"),
              Lines{"t.grid:1:7: malformed header: 'name' contains byte 0xE0 (not UTF-8)"});
    EXPECT_EQ(errorsOf("description: \xED\xB2\x80\n>>\n"),
              Lines{"t.grid:1:14: malformed header: 'description' contains byte 0xED (not UTF-8)"});
}

TEST(GridValidation, Tab)
{
    const std::string message = "tab character in the grid; use '.' or spaces for empty cells";
    EXPECT_EQ(errorsOf(">\t>\n"), Lines{"t.grid:1:2: " + message});
    EXPECT_EQ(errorsOf(">>\n\t>\n"), Lines{"t.grid:2:1: " + message});
    EXPECT_EQ(errorsOf(">\t\t>\n"), (Lines{"t.grid:1:2: " + message, "t.grid:1:3: " + message}));
}

TEST(GridValidation, EmptyOrganism)
{
    const Lines expected{"t.grid:1:1: empty organism: the grid has no modules"};
    EXPECT_EQ(errorsOf(""), expected);
    EXPECT_EQ(errorsOf("\xEF\xBB\xBF"), expected);
    EXPECT_EQ(errorsOf("\n\n  \n"), expected);
    EXPECT_EQ(errorsOf("# only a comment\nname: x\ndescription: y\n\n...\n. .\n"), expected);
    EXPECT_EQ(errorsOf("name: x\n.....\n#>>\n"), expected);
}

TEST(GridValidation, DisconnectedPartsNameTheirModules)
{
    const std::string tail = " (modules dock only to the four side neighbours)";
    EXPECT_EQ(errorsOf(">> >\n"),
              Lines{"t.grid:1:4: the organism is in 2 disconnected parts: modules 1, 2; module 3" + tail});
    EXPECT_EQ(errorsOf(">.\n.>\n"),
              Lines{"t.grid:2:2: the organism is in 2 disconnected parts: module 1; module 2" + tail});
    EXPECT_EQ(errorsOf("v.>\n>.>\n"),
              Lines{"t.grid:1:3: the organism is in 2 disconnected parts: modules 1, 3; modules 2, 4" + tail});
    EXPECT_EQ(errorsOf("name: x\n>.>.>\n"),
              Lines{"t.grid:2:3: the organism is in 3 disconnected parts: module 1; module 2; module 3" + tail});
    EXPECT_EQ(errorsOf(">>\n\n>>\n"),
              Lines{"t.grid:3:1: the organism is in 2 disconnected parts: modules 1, 2; modules 3, 4" + tail});

    const GridParseResult result = parseGrid("v.>\n>.>\n", "t.grid");
    EXPECT_EQ(connectedParts(result.organism), (std::vector<std::vector<int>>{{1, 3}, {2, 4}}));
    EXPECT_EQ(connectedParts(parseGrid(".^.\n>>>\n.v.\n", "t.grid").organism),
              (std::vector<std::vector<int>>{{1, 2, 3, 4, 5}}));
}

TEST(GridValidation, TooManyModules)
{
    const std::string message = "too many modules: the limit is 64";
    const std::string block = repeat(repeat(">", 8) + "\n", 9);
    EXPECT_EQ(errorsOf(block), Lines{"t.grid:9:1: " + message});
    EXPECT_EQ(errorsOf("name: big\n" + block), Lines{"t.grid:10:1: " + message});
    const std::string row32 = repeat(">", 32);
    EXPECT_EQ(errorsOf(row32 + "\n" + row32 + "\n..v\n"), Lines{"t.grid:3:3: " + message});
    EXPECT_EQ(errorsOf(repeat(row32 + "\n", 2)).size(), 0u);
}

TEST(GridValidation, TooManyRows)
{
    const std::string message = "the grid has more than 32 rows (the limit is 32x32 cells)";
    EXPECT_EQ(errorsOf(repeat("v\n", 33)), Lines{"t.grid:33:1: " + message});
    EXPECT_EQ(errorsOf(repeat("v\n", 40)), Lines{"t.grid:33:1: " + message});
    EXPECT_EQ(errorsOf("name: tall\n# comment\n" + repeat("v\n", 33)), Lines{"t.grid:35:1: " + message});
    EXPECT_EQ(errorsOf(">\n" + repeat("\n", 31) + ">\n"), Lines{"t.grid:33:1: " + message});
    EXPECT_EQ(errorsOf(repeat(".\n", 32) + ">\n"), Lines{"t.grid:33:1: " + message});
}

TEST(GridValidation, TooWideRow)
{
    const std::string message = "the row is wider than 32 cells (the limit is 32x32 cells)";
    EXPECT_EQ(errorsOf(repeat(">", 33) + "\n"), Lines{"t.grid:1:33: " + message});
    EXPECT_EQ(errorsOf(repeat(">", 40) + "\n"), Lines{"t.grid:1:33: " + message});
    EXPECT_EQ(errorsOf(repeat(".", 32) + ">\n"), Lines{"t.grid:1:33: " + message});
    EXPECT_EQ(errorsOf(repeat(" ", 32) + ">\n"), Lines{"t.grid:1:33: " + message});
    EXPECT_EQ(errorsOf(">\n" + repeat(".", 32) + ">\n" + repeat(".", 33) + ">>\n"),
              (Lines{"t.grid:2:33: " + message, "t.grid:3:33: " + message}));
}

TEST(GridValidation, MalformedHeaderUnknownKey)
{
    const std::string tail = "' (expected name, description, author or format)";
    EXPECT_EQ(errorsOf("colour: red\n>>\n"), Lines{"t.grid:1:1: malformed header: unknown key 'colour" + tail});
    EXPECT_EQ(errorsOf("name: x\n  Colour_2: red\n>>\n"),
              Lines{"t.grid:2:3: malformed header: unknown key 'colour_2" + tail});
}

TEST(GridValidation, MalformedHeaderDuplicateKey)
{
    EXPECT_EQ(errorsOf("name: a\nName: b\n>>\n"), Lines{"t.grid:2:1: malformed header: duplicate key 'name'"});
    EXPECT_EQ(errorsOf("format: 1\ndescription: a\n FORMAT: 1\n>>\n"),
              Lines{"t.grid:3:2: malformed header: duplicate key 'format'"});
}

TEST(GridValidation, MalformedHeaderEmptyName)
{
    const Lines expected{"t.grid:1:6: malformed header: 'name:' needs a value"};
    EXPECT_EQ(errorsOf("name:\n>>\n"), expected);
    EXPECT_EQ(errorsOf("name:   \t\n>>\n"), expected);
    EXPECT_EQ(errorsOf("name:\r\n>>\r\n"), expected);
}

TEST(GridValidation, MalformedHeaderAfterGrid)
{
    EXPECT_EQ(errorsOf(">>\nname: x\n"),
              Lines{"t.grid:2:1: malformed header: header line 'name:' after the grid has started; "
                    "headers go above the grid"});
    EXPECT_EQ(errorsOf("name: x\n>>\n\n  Foo: 1\n"),
              Lines{"t.grid:4:3: malformed header: header line 'foo:' after the grid has started; "
                    "headers go above the grid"});
}

TEST(GridValidation, MalformedHeaderUnsupportedFormat)
{
    const std::string tail = "' (this version reads format 1)";
    EXPECT_EQ(errorsOf("format: 2\n>>\n"),
              Lines{"t.grid:1:9: malformed header: unsupported format version '2" + tail});
    EXPECT_EQ(errorsOf("format:1.0\n>>\n"),
              Lines{"t.grid:1:8: malformed header: unsupported format version '1.0" + tail});
    EXPECT_EQ(errorsOf("name: x\nformat:   10\n>>\n"),
              Lines{"t.grid:2:11: malformed header: unsupported format version '10" + tail});
    EXPECT_EQ(errorsOf("format:\n>>\n"),
              Lines{"t.grid:1:8: malformed header: unsupported format version '" + tail});
}

TEST(GridValidation, MalformedHeaderControlCharacter)
{
    EXPECT_EQ(errorsOf("description: a\x01z\n>>\n"),
              Lines{"t.grid:1:15: malformed header: 'description' contains control character U+0001"});
    EXPECT_EQ(errorsOf("name: a\tb\n>>\n"),
              Lines{"t.grid:1:8: malformed header: 'name' contains control character U+0009"});
}

TEST(GridValidation, MalformedHeaderValueTooLong)
{
    EXPECT_EQ(errorsOf("name: " + std::string(201, 'a') + "\n>>\n"),
              Lines{"t.grid:1:7: malformed header: 'name' is longer than 200 bytes"});
}

TEST(GridValidation, EveryProblemIsReportedInFileOrder)
{
    EXPECT_EQ(errorsOf("colour: x\n>\t>x\nname: late\n"),
              (Lines{"t.grid:1:1: malformed header: unknown key 'colour' (expected name, description, author or format)",
                     "t.grid:2:2: tab character in the grid; use '.' or spaces for empty cells",
                     "t.grid:2:4: unknown character 'x'" + kExpected,
                     "t.grid:3:1: malformed header: header line 'name:' after the grid has started; "
                     "headers go above the grid"}));
}

TEST(GridValidation, TooManyErrorsGivesUp)
{
    const Lines lines = errorsOf(repeat("xxx\n", 20));
    ASSERT_EQ(lines.size(), grid::kMaxErrorsPerFile + 1);
    EXPECT_EQ(lines[0], "t.grid:1:1: unknown character 'x'" + kExpected);
    EXPECT_EQ(lines[49], "t.grid:17:2: unknown character 'x'" + kExpected);
    EXPECT_EQ(lines[50], "t.grid:17:3: too many errors; giving up on this file");
}

TEST(GridValidation, ValidatorChecksOrganismsBuiltInCode)
{
    const Orientation o{Direction::East, HingeKind::Pitch};
    EXPECT_EQ(messages(validateOrganism(Organism(), "f")), Lines{"f:1:1: empty organism: the grid has no modules"});

    std::vector<Module> many;
    for (int r = 0; r < 5; ++r)
        for (int c = 0; c < 13; ++c)
            many.push_back({0, r, c, o, r + 1, c + 1});
    EXPECT_EQ(messages(validateOrganism(Organism("n", "", many), "f")),
              Lines{"f:5:13: too many modules: 65, the limit is 64"});

    std::vector<Module> wide;
    for (int c = 0; c < 40; ++c)
        wide.push_back({0, 0, c, o, 1, c + 1});
    EXPECT_EQ(messages(validateOrganism(Organism("n", "", wide), "f")),
              Lines{"f:1:1: the organism spans 1x40 cells; the limit is 32x32"});

    EXPECT_EQ(messages(validateOrganism(Organism("n", "", {{0, 0, 0, o, 7, 3}, {0, 2, 0, o, 9, 3}}), "f")),
              Lines{"f:9:3: the organism is in 2 disconnected parts: module 1; module 2 "
                    "(modules dock only to the four side neighbours)"});
    EXPECT_TRUE(validateOrganism(Organism("n", "", {{0, 0, 0, o, 1, 1}, {0, 1, 0, o, 2, 1}}), "f").empty());
}

TEST(GridValidation, DirectoryPath)
{
    const std::string dir = std::string(LOCO_SOURCE_DIR) + "/robots";
    const GridParseResult result = loadGridFile(dir);
    EXPECT_FALSE(result.ok());
    EXPECT_EQ(result.errors, (Errors{{dir, 0, 0, "cannot open: is a directory, expected a .grid file"}}));
    EXPECT_EQ(result.errors.front().toString(), dir + ": cannot open: is a directory, expected a .grid file");
    EXPECT_TRUE(result.organism.isEmpty());
}

TEST(GridValidation, MissingFile)
{
    const QTemporaryDir tmp;
    ASSERT_TRUE(tmp.isValid());
    const std::string path = tmp.filePath(QStringLiteral("absent.grid")).toStdString();
    const GridParseResult result = loadGridFile(path);
    EXPECT_EQ(result.errors, (Errors{{path, 0, 0, "cannot open: no such file"}}));
    EXPECT_EQ(result.errors.front().toString(), path + ": cannot open: no such file");
}

TEST(GridValidation, FileOverOneMebibyte)
{
    const QTemporaryDir tmp;
    ASSERT_TRUE(tmp.isValid());
    std::string text = "name: big\n>>\n";
    while (text.size() < grid::kMaxFileBytes)
        text += "#" + std::string(std::min<std::size_t>(99, grid::kMaxFileBytes - text.size()), 'c') + "\n";
    text.resize(grid::kMaxFileBytes);
    const QString atLimit = tmp.filePath(QStringLiteral("limit.grid"));
    writeFile(atLimit, text);
    const GridParseResult ok = loadGridFile(atLimit.toStdString());
    EXPECT_TRUE(ok.ok()) << (ok.errors.empty() ? "" : ok.errors.front().toString());
    EXPECT_EQ(ok.organism.moduleCount(), 2);

    const std::string message = "file is larger than the 1024 KiB limit for robot files";
    const QString over = tmp.filePath(QStringLiteral("over.grid"));
    writeFile(over, text + "\n");
    const GridParseResult big = loadGridFile(over.toStdString());
    EXPECT_EQ(big.errors, (Errors{{over.toStdString(), 0, 0, message}}));
    EXPECT_EQ(big.errors.front().toString(), over.toStdString() + ": " + message);
    EXPECT_TRUE(big.organism.isEmpty());

    const QString huge = tmp.filePath(QStringLiteral("huge.grid"));
    writeFile(huge, repeat(text, 3));
    EXPECT_EQ(messages(loadGridFile(huge.toStdString()).errors), Lines{huge.toStdString() + ": " + message});

    EXPECT_EQ(errorsOf(text + " "), Lines{"t.grid: " + message});
}

TEST(GridValidation, DevicesGiveErrors)
{
    EXPECT_EQ(messages(loadGridFile("/dev/null").errors),
              Lines{"/dev/null:1:1: empty organism: the grid has no modules"});
    const GridParseResult zero = loadGridFile("/dev/zero");
    EXPECT_FALSE(zero.ok());
    EXPECT_LE(zero.errors.size(), grid::kMaxErrorsPerFile + 1);
}

TEST(GridValidation, BinaryGarbageGivesErrorsWithoutCrash)
{
    std::mt19937 random(20240611);
    std::uniform_int_distribution<int> byte(0, 255);
    std::uniform_int_distribution<int> length(1, 8192);
    for (int round = 0; round < 200; ++round) {
        std::string bytes(static_cast<std::size_t>(length(random)), '\0');
        for (char &c : bytes)
            c = static_cast<char>(byte(random));
        const GridParseResult result = parseGrid(bytes, "garbage.bin");
        ASSERT_FALSE(result.ok()) << "round " << round;
        EXPECT_LE(result.errors.size(), grid::kMaxErrorsPerFile + 1);
        for (const Error &e : result.errors) {
            EXPECT_EQ(e.file, "garbage.bin");
            EXPECT_GE(e.line, 1);
            EXPECT_GE(e.column, 1);
            EXPECT_FALSE(e.message.empty());
        }
    }

    const QTemporaryDir tmp;
    ASSERT_TRUE(tmp.isValid());
    const QString path = tmp.filePath(QStringLiteral("garbage.grid"));
    std::string bytes(4096, '\0');
    for (char &c : bytes)
        c = static_cast<char>(byte(random));
    writeFile(path, bytes);
    const GridParseResult fromFile = loadGridFile(path.toStdString());
    EXPECT_FALSE(fromFile.ok());
    Errors expected = parseGrid(bytes, path.toStdString()).errors;
    EXPECT_EQ(fromFile.errors, expected);

    const QString zeros = tmp.filePath(QStringLiteral("zeros.grid"));
    writeFile(zeros, std::string(3, '\0'));
    const Lines zeroErrors = messages(loadGridFile(zeros.toStdString()).errors);
    ASSERT_EQ(zeroErrors.size(), 3u);
    EXPECT_EQ(zeroErrors[0], zeros.toStdString() + ":1:1: unknown character control character U+0000" + kExpected);
}

} // namespace
} // namespace loco
