// SPDX-License-Identifier: GPL-3.0-or-later
#include "organism/gridfile.h"
#include "organism/gridlimits.h"
#include "organism/gridparser.h"
#include "organism/gridwriter.h"

#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QTemporaryDir>

#include <gtest/gtest.h>

#include <cctype>
#include <set>
#include <string>
#include <vector>

namespace loco {
namespace {

const QString kRobotDir = QStringLiteral(LOCO_SOURCE_DIR "/robots");
const std::string kAlphabet = "><^vENWS";

std::vector<std::string> robotFiles()
{
    std::vector<std::string> files;
    const QDir dir(kRobotDir);
    for (const QString &name : dir.entryList({QStringLiteral("*.grid")}, QDir::Files, QDir::Name))
        files.push_back(dir.filePath(name).toStdString());
    return files;
}

std::string stemOf(const std::string &path)
{
    return QFileInfo(QString::fromStdString(path)).completeBaseName().toStdString();
}

std::string readFile(const std::string &path)
{
    QFile file(QString::fromStdString(path));
    if (!file.open(QIODevice::ReadOnly))
        return {};
    return file.readAll().toStdString();
}

std::vector<std::string> splitLines(const std::string &text)
{
    std::vector<std::string> lines;
    std::size_t start = 0;
    while (start < text.size()) {
        const std::size_t nl = text.find('\n', start);
        const std::size_t end = nl == std::string::npos ? text.size() : nl;
        lines.push_back(text.substr(start, end - start));
        start = end + 1;
    }
    return lines;
}

std::string joinLines(const std::vector<std::string> &lines, const std::string &eol = "\n")
{
    std::string text;
    for (const std::string &line : lines)
        text += line + eol;
    return text;
}

std::string errorText(const GridParseResult &result)
{
    std::string text;
    for (const Error &e : result.errors)
        text += e.toString() + "\n";
    return text;
}

void expectSameOrganism(const Organism &a, const Organism &b)
{
    EXPECT_TRUE(a.sameShape(b));
    EXPECT_EQ(a.name(), b.name());
    EXPECT_EQ(a.description(), b.description());
    EXPECT_EQ(a.canonicalGrid(), b.canonicalGrid());
    EXPECT_EQ(a.contentHash(), b.contentHash());
    ASSERT_EQ(a.moduleCount(), b.moduleCount());
    for (const Module &m : a.modules()) {
        const Module &n = b.module(m.id);
        EXPECT_EQ(m.row, n.row);
        EXPECT_EQ(m.col, n.col);
        EXPECT_EQ(m.orientation, n.orientation);
        ASSERT_EQ(a.neighbors(m.id).size(), b.neighbors(m.id).size());
        for (std::size_t i = 0; i < a.neighbors(m.id).size(); ++i) {
            EXPECT_EQ(a.neighbors(m.id)[i].side, b.neighbors(m.id)[i].side);
            EXPECT_EQ(a.neighbors(m.id)[i].moduleId, b.neighbors(m.id)[i].moduleId);
        }
    }
}

class RobotRoundTrip : public ::testing::TestWithParam<std::string>
{
protected:
    void SetUp() override
    {
        m_text = readFile(GetParam());
        ASSERT_FALSE(m_text.empty()) << GetParam();
        const GridParseResult result = parseGrid(m_text, GetParam());
        ASSERT_TRUE(result.ok()) << errorText(result);
        m_organism = result.organism;
        for (const Module &m : m_organism.modules())
            m_gridLines.insert(m.sourceLine);
    }

    Organism parseVariant(const std::string &text) const
    {
        const GridParseResult result = parseGrid(text, GetParam());
        EXPECT_TRUE(result.ok()) << errorText(result) << text;
        return result.organism;
    }

    bool isGridLine(std::size_t index) const { return m_gridLines.count(static_cast<int>(index) + 1) > 0; }

    std::string m_text;
    Organism m_organism;
    std::set<int> m_gridLines;
};

TEST_P(RobotRoundTrip, WriteThenParseGivesTheSameOrganism)
{
    const std::string written = writeGrid(m_organism);
    const GridParseResult again = parseGrid(written, "copy.grid");
    ASSERT_TRUE(again.ok()) << errorText(again) << written;
    expectSameOrganism(m_organism, again.organism);
    EXPECT_EQ(writeGrid(again.organism), written);
    EXPECT_EQ(written, "# LocoStudio organism grid (docs/robot-format.md)\nformat: 1\nname: " + m_organism.name()
                           + "\ndescription: " + m_organism.description() + "\n" + m_organism.canonicalGrid());
}

TEST_P(RobotRoundTrip, HashIgnoresCommentsNameDescriptionAndLayout)
{
    const std::string hash = m_organism.contentHash();
    const std::vector<std::string> lines = splitLines(m_text);

    std::vector<std::string> edited;
    for (std::size_t i = 0; i < lines.size(); ++i) {
        const std::string &line = lines[i];
        if (line.starts_with("name:"))
            edited.push_back("name: renamed robot");
        else if (line.starts_with("description:"))
            edited.push_back("description: something else entirely");
        else if (isGridLine(i))
            edited.push_back(line + "   # a new comment");
        else
            edited.push_back(line);
    }
    edited.insert(edited.begin(), "# a comment above everything");
    edited.insert(edited.begin() + 1, "author: Somebody");
    const Organism renamed = parseVariant(joinLines(edited));
    EXPECT_EQ(renamed.name(), "renamed robot");
    EXPECT_EQ(renamed.description(), "something else entirely");
    EXPECT_EQ(renamed.contentHash(), hash);

    std::vector<std::string> bare;
    for (std::size_t i = 0; i < lines.size(); ++i)
        if (isGridLine(i))
            bare.push_back(lines[i].substr(0, lines[i].find('#')));
    const Organism stripped = parseVariant(joinLines(bare));
    EXPECT_EQ(stripped.description(), "");
    EXPECT_EQ(stripped.contentHash(), hash);

    std::vector<std::string> shifted{"name: shifted", "", "...."};
    for (std::size_t i = 0; i < lines.size(); ++i)
        if (isGridLine(i))
            shifted.push_back(". " + lines[i] + " ");
    const Organism moved = parseVariant(joinLines(shifted, "\r\n"));
    EXPECT_EQ(moved.name(), "shifted");
    EXPECT_EQ(moved.contentHash(), hash);

    Organism copy = m_organism;
    copy.setName("other");
    copy.setDescription("other text");
    EXPECT_EQ(copy.contentHash(), hash);
}

TEST_P(RobotRoundTrip, HashChangesWhenOneOrientationChanges)
{
    const std::vector<std::string> lines = splitLines(m_text);
    std::set<std::string> hashes{m_organism.contentHash()};
    int variants = 0;
    for (const Module &m : m_organism.modules()) {
        const char original = orientationChar(m.orientation);
        for (char replacement : kAlphabet) {
            if (replacement == original)
                continue;
            SCOPED_TRACE(std::string("module ") + std::to_string(m.id) + " -> " + replacement);
            std::vector<std::string> changed = lines;
            std::string &line = changed[static_cast<std::size_t>(m.sourceLine - 1)];
            ASSERT_EQ(line[static_cast<std::size_t>(m.sourceColumn - 1)], original);
            line[static_cast<std::size_t>(m.sourceColumn - 1)] = replacement;
            const Organism other = parseVariant(joinLines(changed));
            EXPECT_NE(other.contentHash(), m_organism.contentHash());
            EXPECT_FALSE(other.sameShape(m_organism));
            EXPECT_EQ(orientationChar(other.module(m.id).orientation), replacement);
            hashes.insert(other.contentHash());
            ++variants;
        }
    }
    EXPECT_EQ(variants, 7 * m_organism.moduleCount());
    EXPECT_EQ(hashes.size(), static_cast<std::size_t>(variants) + 1);
}

TEST_P(RobotRoundTrip, SaveAndLoadInTemporaryDirectory)
{
    const QTemporaryDir tmp;
    ASSERT_TRUE(tmp.isValid());
    const std::string path = tmp.filePath(QString::fromStdString(stemOf(GetParam()) + ".grid")).toStdString();

    ASSERT_TRUE(saveGridFile(m_organism, path).ok());
    EXPECT_EQ(readFile(path), writeGrid(m_organism));
    const GridParseResult loaded = loadGridFile(path);
    ASSERT_TRUE(loaded.ok()) << errorText(loaded);
    expectSameOrganism(m_organism, loaded.organism);

    Organism edited = m_organism;
    edited.setName("edited");
    edited.setDescription("saved over the old file");
    ASSERT_TRUE(saveGridFile(edited, path).ok());
    const GridParseResult reloaded = loadGridFile(path);
    ASSERT_TRUE(reloaded.ok()) << errorText(reloaded);
    EXPECT_EQ(reloaded.organism.name(), "edited");
    EXPECT_EQ(reloaded.organism.description(), "saved over the old file");
    EXPECT_EQ(reloaded.organism.contentHash(), m_organism.contentHash());
    EXPECT_EQ(QDir(tmp.path()).entryList(QDir::Files | QDir::Hidden | QDir::NoDotAndDotDot).size(), 1);
}

std::string testName(const ::testing::TestParamInfo<std::string> &info)
{
    std::string name = stemOf(info.param);
    for (char &c : name)
        if (!std::isalnum(static_cast<unsigned char>(c)))
            c = '_';
    return name;
}

INSTANTIATE_TEST_SUITE_P(Robots, RobotRoundTrip, ::testing::ValuesIn(robotFiles()), testName);

TEST(GridRoundTrip, RobotDirectoryHasTheShippedRobots)
{
    std::set<std::string> stems;
    for (const std::string &file : robotFiles())
        stems.insert(stemOf(file));
    for (const char *stem : {"cross", "lizard", "quadruped", "s-shape", "snake3", "snake4", "snake5"})
        EXPECT_EQ(stems.count(stem), 1u) << stem;
}

TEST(GridRoundTrip, ContentHashIsSha256OfTheVersionedCanonicalGrid)
{
    const GridParseResult snake = parseGrid("name: s\n>>>>>\n", "s.grid");
    ASSERT_TRUE(snake.ok());
    EXPECT_EQ(snake.organism.contentHash(), "cfb36c8e516f2e0438e4d8a46387dd4243246368dab04c4b7c7dcf602cfc390b");
    EXPECT_EQ(loadGridFile(LOCO_SOURCE_DIR "/robots/snake5.grid").organism.contentHash(),
              snake.organism.contentHash());
}

TEST(GridRoundTrip, HashChangesWithTheShape)
{
    std::set<std::string> hashes;
    for (const char *text : {">>>>\n", ">>>>>\n", ">>>>\n>\n", ">>>>\n...>\n", ">\n>>>>\n", "v\nv\nv\nv\n"}) {
        const GridParseResult result = parseGrid(text, "t.grid");
        ASSERT_TRUE(result.ok()) << text;
        hashes.insert(result.organism.contentHash());
    }
    EXPECT_EQ(hashes.size(), 6u);
}

TEST(GridRoundTrip, WriterMakesHeaderValuesParseable)
{
    const GridParseResult base = parseGrid(">>\n", "base.grid");
    ASSERT_TRUE(base.ok());
    Organism o = base.organism;

    o.setName("  two\nlines\tand\x01" "control  ");
    o.setDescription(std::string(300, 'd'));
    GridParseResult again = parseGrid(writeGrid(o), "x.grid");
    ASSERT_TRUE(again.ok()) << errorText(again);
    EXPECT_EQ(again.organism.name(), "two lines and control");
    EXPECT_EQ(again.organism.description(), std::string(grid::kMaxHeaderValueChars, 'd'));

    std::string accents;
    for (int i = 0; i < 150; ++i)
        accents += "\xC3\xA9";
    o.setName("a" + accents);
    o.setDescription(accents);
    again = parseGrid(writeGrid(o), "x.grid");
    ASSERT_TRUE(again.ok()) << errorText(again);
    EXPECT_EQ(again.organism.name(), "a" + accents.substr(0, 198));
    EXPECT_EQ(again.organism.description(), accents.substr(0, 200));

    o.setName("");
    o.setDescription("   ");
    const std::string written = writeGrid(o);
    EXPECT_EQ(written.find("name:"), std::string::npos);
    EXPECT_EQ(written.find("description:"), std::string::npos);
    again = parseGrid(written, "dir/fallback.grid");
    ASSERT_TRUE(again.ok()) << errorText(again);
    EXPECT_EQ(again.organism.name(), "fallback");
    EXPECT_EQ(again.organism.canonicalGrid(), ">>\n");
}

TEST(GridRoundTrip, SaveFailsCleanly)
{
    const QTemporaryDir tmp;
    ASSERT_TRUE(tmp.isValid());
    const GridParseResult snake = loadGridFile(LOCO_SOURCE_DIR "/robots/snake3.grid");
    ASSERT_TRUE(snake.ok());

    const std::string missingDir = tmp.filePath(QStringLiteral("no/such/dir/x.grid")).toStdString();
    const Result<void> saved = saveGridFile(snake.organism, missingDir);
    ASSERT_FALSE(saved.ok());
    EXPECT_EQ(saved.error().file, missingDir);
    EXPECT_EQ(saved.error().line, 0);
    EXPECT_TRUE(saved.error().message.starts_with("cannot write: ")) << saved.error().message;

    const std::string dirPath = tmp.path().toStdString();
    EXPECT_FALSE(saveGridFile(snake.organism, dirPath).ok());
    EXPECT_TRUE(QFileInfo(tmp.path()).isDir());
}

} // namespace
} // namespace loco
