// SPDX-License-Identifier: GPL-3.0-or-later
#include "projectfile.h"
#include "textposition.h"

#include "studiodocument.h"
#include "atomicfile.h"
#include "boundedfile.h"

#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>

namespace loco {

namespace {

QJsonObject runToJson(const RunRecord &run)
{
    QJsonArray history;
    for (const ProgressRecord &r : run.history)
        history.append(r.toJson());
    QJsonObject out{{QStringLiteral("name"), run.name}, {QStringLiteral("settings"), run.settings},
                    {QStringLiteral("history"), history}};
    if (run.objective.recorded)
        out.insert(QStringLiteral("objective"), run.objective.toJson());
    return out;
}

} // namespace

QByteArray ProjectFile::toJson(const StudioDocument &document)
{
    return QJsonDocument(toObject(document)).toJson(QJsonDocument::Indented);
}

QJsonObject ProjectFile::toObject(const StudioDocument &document)
{
    QJsonArray cells;
    for (const auto &[cell, orientation] : document.cells())
        cells.append(QJsonArray{cell.row, cell.col, QString(QLatin1Char(orientationChar(orientation)))});
    // Each gait's results sit beside it (not by key: a key of another
    // version's gait JSON would not match).
    auto withResults = [&document](QJsonObject entry, const Gait &gait) {
        entry.insert(QStringLiteral("gait"), QJsonDocument::fromJson(QByteArray::fromStdString(gaitToJson(gait))).object());
        if (const GaitResults *results = document.results(gaitKey(gait)); results && !results->isEmpty())
            entry.insert(QStringLiteral("results"), gaitResultsToJson(*results));
        return entry;
    };
    QJsonArray gaits;
    for (const NamedGait &g : document.gaits())
        gaits.append(withResults(QJsonObject{{QStringLiteral("name"), g.name}}, g.gait));
    QJsonArray runs;
    for (const RunRecord &run : document.runs())
        runs.append(runToJson(run));
    QJsonObject root{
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
        {QStringLiteral("optimizer_settings"), document.settings().toJson()},
        {QStringLiteral("runs"), runs},
    };
    // The library in its own file format (gaitlibrary.h), so `loco push`
    // and `loco library` read what the studio built once it is saved alone.
    if (const auto &library = document.library())
        root.insert(QStringLiteral("gait_library"),
                    QJsonDocument::fromJson(QByteArray::fromStdString(gaitLibraryToJson(*library))).object());
    // Absent without a run, so older projects and older studios read each other.
    if (const auto &run = document.shapeRun())
        root.insert(QStringLiteral("shape_search"), shapeRunToJson(*run));
    // The built-in wave's results, with the wave they belong to: another
    // version's or another physics' wave does not take them.
    if (const auto wave = document.builtInWave()) {
        const QJsonObject entry = withResults({}, wave->gait);
        if (entry.contains(QStringLiteral("results")))
            root.insert(QStringLiteral("built_in_wave"), entry);
    }
    return root;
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
        const auto [line, column] = lineColumnAt(json, parseError.offset);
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
    std::map<QByteArray, GaitResults> results;
    // A gait entry and its results; false (with the error set) when either is bad.
    auto readGait = [&](const QJsonObject &entry, const std::string &what, std::optional<Gait> &gait,
                        std::optional<Error> &error) {
        const QByteArray gaitJson = QJsonDocument(entry.value(QStringLiteral("gait")).toObject()).toJson();
        auto read = gaitFromJson(std::string_view(gaitJson.constData(), static_cast<std::size_t>(gaitJson.size())), file);
        if (!read) {
            error = fail(what + ": " + read.error().message);
            return false;
        }
        gait = std::move(*read);
        if (!entry.contains(QStringLiteral("results")))
            return true;
        QString resultsError;
        const auto gaitResults = gaitResultsFromJson(entry.value(QStringLiteral("results")).toObject(),
                                                     gait->moduleCount, &resultsError);
        if (!gaitResults) {
            error = fail(what + ": " + resultsError.toStdString());
            return false;
        }
        if (!gaitResults->isEmpty())
            results[gaitKey(*gait)] = *gaitResults;
        return true;
    };
    for (const QJsonValue &v : root.value(QStringLiteral("gaits")).toArray()) {
        const QJsonObject entry = v.toObject();
        std::optional<Gait> gait;
        std::optional<Error> error;
        if (!readGait(entry, "gait '" + entry.value(QStringLiteral("name")).toString().toStdString() + "'", gait, error))
            return error;
        gaits.push_back({entry.value(QStringLiteral("name")).toString(), std::move(*gait)});
    }
    if (root.contains(QStringLiteral("built_in_wave"))) {
        std::optional<Gait> wave;
        std::optional<Error> error;
        if (!readGait(root.value(QStringLiteral("built_in_wave")).toObject(), "built_in_wave", wave, error))
            return error;
    }
    const auto failures = FailureScenario::parse(root.value(QStringLiteral("failures")).toString().toStdString(), 0);
    if (!failures)
        return fail("failures: " + failures.error().message);
    QString settingsError;
    const auto settings = OptimizerSettings::fromJson(root.value(QStringLiteral("optimizer_settings")).toObject(),
                                                      &settingsError);
    if (!settings)
        return fail("optimizer_settings: " + settingsError.toStdString());
    std::optional<GaitLibrary> library;
    if (root.contains(QStringLiteral("gait_library"))) {
        // Its own line and column would point into a copy: the project's member is named instead.
        const QByteArray text = QJsonDocument(root.value(QStringLiteral("gait_library")).toObject()).toJson();
        auto read = gaitLibraryFromJson(std::string_view(text.constData(), static_cast<std::size_t>(text.size())), file);
        if (!read)
            return fail("gait_library: " + read.error().message);
        library = std::move(*read);
    }
    std::optional<ShapeRun> shapeRun;
    if (root.contains(QStringLiteral("shape_search"))) {
        QString why;
        shapeRun = shapeRunFromJson(root.value(QStringLiteral("shape_search")).toObject(), &why);
        if (!shapeRun)
            return fail("shape_search: " + why.toStdString());
    }
    std::vector<RunRecord> runs;
    for (const QJsonValue &v : root.value(QStringLiteral("runs")).toArray()) {
        const QJsonObject r = v.toObject();
        RunRecord run{r.value(QStringLiteral("name")).toString(), r.value(QStringLiteral("settings")).toString(), {}};
        for (const QJsonValue &h : r.value(QStringLiteral("history")).toArray())
            run.history.push_back(ProgressRecord::fromJson(h.toObject()));
        // Older projects do not say what a run measured: its own axis, "not recorded".
        run.objective = RunObjective::fromJson(r.value(QStringLiteral("objective")).toObject());
        runs.push_back(std::move(run));
    }

    // Everything read: only now change the document.
    StudioDocument::Content content;
    content.fileName = fileName;
    content.cells = std::move(cells);
    content.name = organism.value(QStringLiteral("name")).toString();
    content.description = organism.value(QStringLiteral("description")).toString();
    content.failures = *failures;
    content.gaits = std::move(gaits);
    content.currentGait = root.value(QStringLiteral("current_gait")).toInt(-1);
    content.settings = *settings;
    content.runs = std::move(runs);
    content.results = std::move(results);
    content.library = std::move(library);
    content.shapeRun = std::move(shapeRun);
    document.replace(std::move(content));
    return std::nullopt;
}

std::optional<Error> ProjectFile::save(const StudioDocument &document, const QString &path)
{
    if (auto written = writeFileAtomically(path, toJson(document)); !written)
        return written.error();
    return std::nullopt;
}

std::optional<Error> ProjectFile::readFile(const QString &path, QByteArray &bytes)
{
    Result<QByteArray> read = readBoundedFile(path, files::kProject);
    if (!read)
        return read.error();
    bytes = std::move(*read);
    return std::nullopt;
}

std::optional<Error> ProjectFile::load(const QString &path, StudioDocument &document)
{
    QByteArray bytes;
    if (auto error = readFile(path, bytes))
        return error;
    return fromJson(bytes, path, document);
}

std::optional<Error> ProjectFile::saveRecoveryCopy(const StudioDocument &document, const QString &copyPath,
                                                   const QString &workFile)
{
    QJsonObject root = toObject(document);
    root.insert(QLatin1String(kRecoveryOfKey), workFile);
    if (auto written = writeFileAtomically(copyPath, QJsonDocument(root).toJson(QJsonDocument::Indented)); !written)
        return written.error();
    return std::nullopt;
}

std::optional<ProjectFile::RecoveryCopy> ProjectFile::readRecoveryCopy(const QString &copyPath, StudioDocument *document,
                                                                       Error *error)
{
    QByteArray bytes;
    if (auto why = readFile(copyPath, bytes)) {
        if (error)
            *error = *why;
        return std::nullopt;
    }
    const QJsonObject root = QJsonDocument::fromJson(bytes).object();
    RecoveryCopy copy{root.value(QStringLiteral("organism")).toObject().value(QStringLiteral("name")).toString(),
                      root.value(QLatin1String(kRecoveryOfKey)).toString()};
    if (document) {
        if (auto why = fromJson(bytes, copyPath, *document)) {
            if (error)
                *error = *why;
            return std::nullopt;
        }
    }
    return copy;
}

} // namespace loco
