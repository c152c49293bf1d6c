#include "projectfile.h"

#include "studiodocument.h"
#include "atomicfile.h"
#include "boundedfile.h"

#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>

namespace loco {

namespace {

std::pair<int, int> lineColumn(const QByteArray &text, qsizetype offset)
{
    int line = 1, column = 1;
    for (qsizetype i = 0; i < offset && i < text.size(); ++i) {
        if (text[i] == '\n') {
            ++line;
            column = 1;
        } else if ((static_cast<unsigned char>(text[i]) & 0xC0) != 0x80) {
            ++column;
        }
    }
    return {line, column};
}

QJsonObject runToJson(const RunRecord &run)
{
    QJsonArray history;
    for (const ProgressRecord &r : run.history)
        history.append(r.toJson());
    return {{QStringLiteral("name"), run.name}, {QStringLiteral("settings"), run.settings},
            {QStringLiteral("history"), history}};
}

} // namespace

QByteArray ProjectFile::toJson(const StudioDocument &document)
{
    QJsonArray cells;
    for (const auto &[cell, orientation] : document.cells())
        cells.append(QJsonArray{cell.row, cell.col, QString(QLatin1Char(orientationChar(orientation)))});
    QJsonArray gaits;
    for (const NamedGait &g : document.gaits())
        gaits.append(QJsonObject{{QStringLiteral("name"), g.name},
                                 {QStringLiteral("gait"), QJsonDocument::fromJson(QByteArray::fromStdString(gaitToJson(g.gait))).object()}});
    QJsonArray runs;
    for (const RunRecord &run : document.runs())
        runs.append(runToJson(run));
    const QJsonObject root{
        {QStringLiteral("format"), QStringLiteral("locostudio-project")},
        {QStringLiteral("version"), kFormatVersion},
        {QStringLiteral("tool"), QStringLiteral("locostudio " LOCO_VERSION)},
        {QStringLiteral("organism"),
         QJsonObject{{QStringLiteral("name"), document.name()},
                     {QStringLiteral("description"), document.description()},
                     {QStringLiteral("cells"), cells}}},
        {QStringLiteral("failures"), QString::fromStdString(document.failures().toString())},
        {QStringLiteral("gaits"), gaits},
        {QStringLiteral("current_gait"), document.currentGait()},
        {QStringLiteral("optimizer_settings"), document.optimizerSettings()},
        {QStringLiteral("runs"), runs},
    };
    return QJsonDocument(root).toJson(QJsonDocument::Indented);
}

std::optional<Error> ProjectFile::fromJson(const QByteArray &json, const QString &fileName, StudioDocument &document)
{
    const std::string file = fileName.toStdString();
    auto fail = [&](std::string message, int line = 0, int column = 0) {
        return std::optional<Error>(Error{file, line, column, std::move(message)});
    };
    QJsonParseError parseError;
    const QJsonDocument doc = QJsonDocument::fromJson(json, &parseError);
    if (parseError.error != QJsonParseError::NoError) {
        const auto [line, column] = lineColumn(json, parseError.offset);
        return fail("corrupt project: " + parseError.errorString().toStdString(), line, column);
    }
    const QJsonObject root = doc.object();
    if (!doc.isObject() || root.value(QStringLiteral("format")).toString() != QLatin1String("locostudio-project"))
        return fail("not a LocoStudio project (\"format\" must be \"locostudio-project\")");
    const int version = root.value(QStringLiteral("version")).toInt(-1);
    if (version > kFormatVersion)
        return fail("written by a newer LocoStudio (project format " + std::to_string(version)
                    + "); this version reads format " + std::to_string(kFormatVersion) + " and older");
    if (version < 1)
        return fail("corrupt project: missing or bad \"version\"");

    const QJsonObject organism = root.value(QStringLiteral("organism")).toObject();
    GridCells cells;
    for (const QJsonValue &v : organism.value(QStringLiteral("cells")).toArray()) {
        const QJsonArray cell = v.toArray();
        const QString c = cell.at(2).toString();
        const auto o = c.size() == 1 ? orientationFromChar(c.at(0).toLatin1()) : std::nullopt;
        if (cell.size() != 3 || !cell.at(0).isDouble() || !cell.at(1).isDouble() || !o)
            return fail("corrupt project: a cell must be [row, column, orientation character]");
        cells[{cell.at(0).toInt(), cell.at(1).toInt()}] = *o;
    }
    std::vector<NamedGait> gaits;
    for (const QJsonValue &v : root.value(QStringLiteral("gaits")).toArray()) {
        const QJsonObject entry = v.toObject();
        const QByteArray gaitJson = QJsonDocument(entry.value(QStringLiteral("gait")).toObject()).toJson();
        auto gait = gaitFromJson(std::string_view(gaitJson.constData(), static_cast<std::size_t>(gaitJson.size())), file);
        if (!gait)
            return fail("gait '" + entry.value(QStringLiteral("name")).toString().toStdString() + "': " + gait.error().message);
        gaits.push_back({entry.value(QStringLiteral("name")).toString(), std::move(*gait)});
    }
    const auto failures = FailureScenario::parse(root.value(QStringLiteral("failures")).toString().toStdString(), 0);
    if (!failures)
        return fail("failures: " + failures.error().message);
    std::vector<RunRecord> runs;
    for (const QJsonValue &v : root.value(QStringLiteral("runs")).toArray()) {
        const QJsonObject r = v.toObject();
        RunRecord run{r.value(QStringLiteral("name")).toString(), r.value(QStringLiteral("settings")).toString(), {}};
        for (const QJsonValue &h : r.value(QStringLiteral("history")).toArray())
            run.history.push_back(ProgressRecord::fromJson(h.toObject()));
        runs.push_back(std::move(run));
    }

    // Everything read: only now change the document.
    document.setFileName(fileName);
    document.setGrid(cells, organism.value(QStringLiteral("name")).toString(),
                     organism.value(QStringLiteral("description")).toString());
    document.setFailures(*failures);
    document.replaceGaits(std::move(gaits));
    document.setCurrentGait(root.value(QStringLiteral("current_gait")).toInt(-1));
    document.setOptimizerSettings(root.value(QStringLiteral("optimizer_settings")).toObject());
    document.replaceRuns(std::move(runs));
    document.undoStack()->clear();
    document.undoStack()->setClean();
    return std::nullopt;
}

std::optional<Error> ProjectFile::save(const StudioDocument &document, const QString &path)
{
    if (auto written = writeFileAtomically(path, toJson(document)); !written)
        return written.error();
    return std::nullopt;
}

std::optional<Error> ProjectFile::load(const QString &path, StudioDocument &document)
{
    const Result<QByteArray> bytes = readBoundedFile(path, files::kProject);
    if (!bytes)
        return bytes.error();
    return fromJson(*bytes, path, document);
}

} // namespace loco
