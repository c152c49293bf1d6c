// SPDX-License-Identifier: GPL-3.0-or-later
#include "gridparser.h"

#include "gridlimits.h"
#include "gridvalidator.h"

#include <cstdio>
#include <optional>
#include <set>

namespace loco {

namespace {

constexpr std::string_view kKnownKeys[] = {"name", "description", "author", "format"};

bool isBlank(char c) { return c == ' ' || c == '\t' || c == '\r'; }
bool isKeyStart(char c) { return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z'); }
bool isKeyChar(char c) { return isKeyStart(c) || (c >= '0' && c <= '9') || c == '_' || c == '-'; }

std::string_view trim(std::string_view s)
{
    while (!s.empty() && isBlank(s.front()))
        s.remove_prefix(1);
    while (!s.empty() && isBlank(s.back()))
        s.remove_suffix(1);
    return s;
}

// One decoded character of a line: its code point (or -1 for a byte that is
// no valid UTF-8) and how many bytes it took.
struct Decoded
{
    long codePoint;
    std::size_t length;
};

Decoded decodeUtf8(std::string_view s, std::size_t i)
{
    const auto b0 = static_cast<unsigned char>(s[i]);
    if (b0 < 0x80)
        return {b0, 1};
    std::size_t len = b0 >= 0xF0 && b0 < 0xF8 ? 4 : b0 >= 0xE0 ? 3 : b0 >= 0xC2 && b0 < 0xE0 ? 2 : 0;
    if (len == 0 || b0 >= 0xF8 || i + len > s.size())
        return {-1, 1};
    long cp = b0 & (0x3F >> (len - 1));
    for (std::size_t k = 1; k < len; ++k) {
        const auto b = static_cast<unsigned char>(s[i + k]);
        if ((b & 0xC0) != 0x80)
            return {-1, 1};
        cp = (cp << 6) | (b & 0x3F);
    }
    constexpr long kShortest[] = {0, 0, 0x80, 0x800, 0x10000};
    if (cp < kShortest[len] || cp > 0x10FFFF || (cp >= 0xD800 && cp <= 0xDFFF))
        return {-1, 1}; // overlong, surrogate or beyond U+10FFFF
    return {cp, len};
}

std::string describeChar(std::string_view line, std::size_t i, Decoded d)
{
    char buf[32];
    if (d.codePoint < 0) {
        std::snprintf(buf, sizeof buf, "byte 0x%02X (not UTF-8)",
                      static_cast<unsigned>(static_cast<unsigned char>(line[i])));
        return buf;
    }
    if (d.codePoint >= 0x21 && d.codePoint < 0x7F) {
        std::snprintf(buf, sizeof buf, "'%c'", static_cast<char>(d.codePoint));
        return buf;
    }
    if (d.codePoint >= 0xA0) {
        std::snprintf(buf, sizeof buf, " (U+%04lX)", d.codePoint);
        return "'" + std::string(line.substr(i, d.length)) + "'" + buf;
    }
    std::snprintf(buf, sizeof buf, "control character U+%04lX", d.codePoint);
    return buf;
}

std::string stemOf(const std::string &fileName)
{
    std::string stem = fileName;
    const auto slash = stem.find_last_of('/');
    if (slash != std::string::npos)
        stem.erase(0, slash + 1);
    if (stem.size() > 5 && stem.ends_with(".grid"))
        stem.erase(stem.size() - 5);
    return stem.empty() ? std::string("unnamed") : stem;
}

class Parser
{
public:
    explicit Parser(std::string fileName) : m_file(std::move(fileName)) {}

    GridParseResult run(std::string_view text);

private:
    void error(int line, int column, std::string message)
    {
        if (m_errors.size() < grid::kMaxErrorsPerFile)
            m_errors.push_back({m_file, line, column, std::move(message)});
        else if (m_errors.size() == grid::kMaxErrorsPerFile)
            m_errors.push_back({m_file, line, column, "too many errors; giving up on this file"});
    }
    bool givenUp() const { return m_errors.size() > grid::kMaxErrorsPerFile; }

    std::optional<std::size_t> headerColon(std::string_view line) const;
    void parseHeader(std::string_view line, std::size_t colon, int lineNo);
    void parseRow(std::string_view line, int lineNo);

    std::string m_file;
    Errors m_errors;
    std::string m_name;
    std::string m_description;
    std::set<std::string, std::less<>> m_seenKeys;
    std::vector<Module> m_modules;
    bool m_gridStarted = false;
    int m_row = 0;
    bool m_tooManyRowsReported = false;
    bool m_tooManyModulesReported = false;
};

// A header line is `key: value` with the key at the line start (after blanks).
std::optional<std::size_t> Parser::headerColon(std::string_view line) const
{
    std::size_t i = 0;
    while (i < line.size() && isBlank(line[i]))
        ++i;
    if (i >= line.size() || !isKeyStart(line[i]))
        return std::nullopt;
    while (i < line.size() && isKeyChar(line[i]))
        ++i;
    while (i < line.size() && isBlank(line[i]))
        ++i;
    if (i < line.size() && line[i] == ':')
        return i;
    return std::nullopt;
}

void Parser::parseHeader(std::string_view line, std::size_t colon, int lineNo)
{
    const std::string_view rawKey = trim(line.substr(0, colon));
    const int keyColumn = static_cast<int>(line.find_first_not_of(" \t") + 1);
    const std::string_view value = trim(line.substr(colon + 1));
    std::size_t valueStart = colon + 1;
    while (valueStart < line.size() && isBlank(line[valueStart]))
        ++valueStart;
    const int valueColumn = static_cast<int>(valueStart + 1); // all before it is ASCII
    std::string key(rawKey);
    for (char &c : key)
        if (c >= 'A' && c <= 'Z')
            c = static_cast<char>(c - 'A' + 'a');

    if (m_gridStarted) {
        error(lineNo, keyColumn, "malformed header: header line '" + key
                                     + ":' after the grid has started; headers go above the grid");
        return;
    }
    bool known = false;
    for (std::string_view k : kKnownKeys)
        known = known || k == key;
    if (!known) {
        error(lineNo, keyColumn,
              "malformed header: unknown key '" + key + "' (expected name, description, author or format)");
        return;
    }
    if (!m_seenKeys.insert(key).second) {
        error(lineNo, keyColumn, "malformed header: duplicate key '" + key + "'");
        return;
    }
    if (value.size() > grid::kMaxHeaderValueChars) {
        error(lineNo, valueColumn, "malformed header: '" + key + "' is longer than "
                                       + std::to_string(grid::kMaxHeaderValueChars) + " bytes");
        return;
    }
    for (std::size_t i = 0, chars = 0; i < value.size(); ++chars) {
        const Decoded d = decodeUtf8(value, i);
        if (d.codePoint < 0 || d.codePoint < 0x20 || d.codePoint == 0x7F) {
            error(lineNo, valueColumn + static_cast<int>(chars),
                  "malformed header: '" + key + "' contains " + describeChar(value, i, d));
            return;
        }
        i += d.length;
    }
    if (key == "name") {
        if (value.empty())
            error(lineNo, valueColumn, "malformed header: 'name:' needs a value");
        m_name = value;
    } else if (key == "description") {
        m_description = value;
    } else if (key == "format") {
        if (value != "1")
            error(lineNo, valueColumn, "malformed header: unsupported format version '"
                                           + std::string(value) + "' (this version reads format 1)");
    }
}

void Parser::parseRow(std::string_view line, int lineNo)
{
    if (!m_gridStarted) {
        m_gridStarted = true;
        m_row = 0;
    }
    const int row = m_row++;
    if (row >= grid::kMaxRows) {
        if (!m_tooManyRowsReported)
            error(lineNo, 1, "the grid has more than " + std::to_string(grid::kMaxRows)
                                 + " rows (the limit is " + std::to_string(grid::kMaxRows) + "x"
                                 + std::to_string(grid::kMaxColumns) + " cells)");
        m_tooManyRowsReported = true;
        return;
    }
    int column = 0; // 0-based cell index = character index in the row
    bool widthReported = false;
    for (std::size_t i = 0; i < line.size() && !givenUp(); ++column) {
        const Decoded d = decodeUtf8(line, i);
        const int col1 = column + 1;
        if (d.codePoint == '#')
            break; // comment to the end of the line
        if (column >= grid::kMaxColumns && d.codePoint != ' ' && !widthReported) {
            error(lineNo, col1, "the row is wider than " + std::to_string(grid::kMaxColumns)
                                    + " cells (the limit is " + std::to_string(grid::kMaxRows) + "x"
                                    + std::to_string(grid::kMaxColumns) + " cells)");
            widthReported = true;
        }
        if (d.codePoint == '.' || d.codePoint == ' ') {
            // empty cell
        } else if (d.codePoint == '\t') {
            error(lineNo, col1, "tab character in the grid; use '.' or spaces for empty cells");
        } else if (auto o = d.codePoint < 0x80 ? orientationFromChar(static_cast<char>(d.codePoint))
                                               : std::nullopt) {
            if (static_cast<int>(m_modules.size()) >= grid::kMaxModules) {
                if (!m_tooManyModulesReported)
                    error(lineNo, col1, "too many modules: the limit is "
                                            + std::to_string(grid::kMaxModules));
                m_tooManyModulesReported = true;
            } else if (!widthReported) {
                m_modules.push_back({0, row, column, *o, lineNo, col1});
            }
        } else {
            error(lineNo, col1, "unknown character " + describeChar(line, i, d)
                                    + "; expected a module (> < ^ v E W N S), '.' or ' ' for an empty cell, or '#'");
        }
        i += d.length;
    }
}

GridParseResult Parser::run(std::string_view text)
{
    if (text.size() > grid::kMaxFileBytes) {
        error(0, 0, "file is larger than the " + std::to_string(grid::kMaxFileBytes / 1024)
                        + " KiB limit for robot files");
        return {Organism(), m_errors};
    }
    if (text.starts_with("\xEF\xBB\xBF"))
        text.remove_prefix(3);

    int lineNo = 0;
    while (!text.empty() && !givenUp()) {
        const std::size_t nl = text.find('\n');
        std::string_view line = text.substr(0, nl);
        text = nl == std::string_view::npos ? std::string_view() : text.substr(nl + 1);
        ++lineNo;
        if (!line.empty() && line.back() == '\r')
            line.remove_suffix(1);
        while (!line.empty() && (line.back() == ' ' || line.back() == '\t'))
            line.remove_suffix(1);

        const std::string_view content = trim(line);
        if (content.starts_with('#'))
            continue;
        if (content.empty()) {
            if (m_gridStarted)
                ++m_row; // an empty row inside or below the grid
            continue;
        }
        if (auto colon = headerColon(line))
            parseHeader(line, *colon, lineNo);
        else
            parseRow(line, lineNo);
    }

    Organism organism(m_name.empty() ? stemOf(m_file) : m_name, m_description, std::move(m_modules));
    if (m_errors.empty()) {
        for (Error &e : validateOrganism(organism, m_file))
            m_errors.push_back(std::move(e));
    }
    return {std::move(organism), std::move(m_errors)};
}

} // namespace

GridParseResult parseGrid(std::string_view text, const std::string &fileName)
{
    return Parser(fileName).run(text);
}

} // namespace loco
