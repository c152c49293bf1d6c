// SPDX-License-Identifier: GPL-3.0-or-later
#include "shapesoutput.h"

#include "atomicfile.h"
#include "fitness/evaluation.h"
#include "optim/optimizerfactory.h"
#include "organism/gridwriter.h"
#include "render/camera.h"
#include "render/offscreenrenderer.h"
#include "shapes/shapesearchjson.h"

#include <QBuffer>
#include <QDir>
#include <QImage>
#include <QJsonArray>
#include <QJsonDocument>

#include <algorithm>
#include <cstdio>
#include <map>

namespace loco::cli {

namespace {

constexpr int kThumbWidth = 200;
constexpr int kThumbHeight = 150;

QString path(const QString &dir, const QString &name)
{
    return QDir(dir).filePath(name);
}

QString shapeName(const ShapeResult &shape)
{
    return QString::fromStdString(shape.organism.name());
}

// A key's rows on one line ("//" cannot be a row), for CSV cells and captions.
QString keyLine(const std::string &key)
{
    QString text = QString::fromStdString(key);
    while (text.endsWith(QLatin1Char('\n')))
        text.chop(1);
    return text.replace(QLatin1Char('\n'), QLatin1Char('/'));
}

QString number(double v, int decimals = 6)
{
    return QString::number(v, 'f', decimals);
}

QString csvCell(QString text)
{
    if (text.contains(QLatin1Char(',')) || text.contains(QLatin1Char('"')))
        text = QLatin1Char('"') + text.replace(QLatin1Char('"'), QStringLiteral("\"\"")) + QLatin1Char('"');
    return text;
}

QString html(const std::string &text)
{
    return QString::fromStdString(text).toHtmlEscaped();
}

// The robot at rest as the gait begins: the first frame the simulation shows.
Result<QByteArray> thumbnail(const ShapeResult &shape, OffscreenRenderer &renderer)
{
    const Simulator simulator(shape.organism, shape.gait.config);
    SimOptions options;
    options.observeEvery = 1;
    bool drawn = false;
    std::string error;
    options.observer = [&](const WorldSnapshot &snapshot) {
        const Camera camera = Camera::framing(snapshot, double(kThumbWidth) / kThumbHeight);
        drawn = renderer.render(snapshot, camera);
        if (!drawn)
            error = renderer.lastError();
        return false; // one frame is all a thumbnail needs
    };
    evaluate(simulator, shape.gait.kind, shape.gait.parameters, {shape.gait.task, shape.gait.weights, 0.1}, options);
    if (!drawn)
        return plainError("cannot render " + shape.organism.name() + ": " + error);
    const QImage image(renderer.rgba().data(), renderer.width(), renderer.height(), QImage::Format_RGBA8888);
    QByteArray bytes;
    QBuffer buffer(&bytes);
    buffer.open(QIODevice::WriteOnly);
    if (!image.save(&buffer, "PNG"))
        return plainError("cannot encode the thumbnail of " + shape.organism.name());
    return bytes;
}

QString bar(double value, double best, const char *colour)
{
    const double width = best > 0 ? std::clamp(value / best, 0.0, 1.0) * 180.0 : 0.0;
    return QStringLiteral("<svg width=\"180\" height=\"10\" role=\"img\"><rect width=\"180\" height=\"10\" "
                          "fill=\"#eee\"/><rect width=\"%1\" height=\"10\" fill=\"%2\"/></svg>")
        .arg(number(width, 1), QLatin1String(colour));
}

} // namespace

Result<void> writeShapeFiles(const QString &dir, const ShapeResult &shape)
{
    if (auto saved = writeFileAtomically(path(dir, shapeName(shape) + QStringLiteral(".grid")),
                                         QByteArray::fromStdString(writeGrid(shape.organism)));
        !saved)
        return saved;
    return saveGaitFile(shape.gait, path(dir, shapeName(shape) + QStringLiteral(".gait.json")).toStdString());
}

Result<void> writeRanking(const QString &dir, const ShapeSearch &search, bool finished)
{
    const std::vector<const ShapeResult *> ranking = search.ranking();
    QString csv = QStringLiteral("rank,shape,key,modules,score,healthy_fitness,healthy_dx_m,worst_failure,"
                                 "worst_failure_dx_m,evaluations,budget,dropped,origin\n");
    QJsonArray shapes;
    int rank = 0;
    for (const ShapeResult *s : ranking) {
        ++rank;
        csv += QStringLiteral("%1,%2,%3,%4,%5,%6,%7,%8,%9,%10,%11,%12,%13\n")
                   .arg(rank)
                   .arg(shapeName(*s), csvCell(keyLine(s->key)))
                   .arg(s->organism.moduleCount())
                   .arg(number(s->score), number(s->healthyFitness), number(s->healthyDx),
                        csvCell(QString::fromStdString(s->worstFailure)),
                        s->worstFailureDx ? number(*s->worstFailureDx) : QString())
                   .arg(s->evaluations)
                   .arg(s->budget)
                   .arg(s->dropped ? QStringLiteral("yes") : QStringLiteral("no"), csvCell(QString::fromStdString(s->origin)));
        QJsonObject o = shapeResultToJson(*s, {}, false);
        o.remove(QStringLiteral("level_scores"));
        o.insert(QStringLiteral("rank"), rank);
        o.insert(QStringLiteral("grid_file"), shapeName(*s) + QStringLiteral(".grid"));
        o.insert(QStringLiteral("gait_file"), shapeName(*s) + QStringLiteral(".gait.json"));
        shapes.append(o);
    }
    const QJsonObject state = search.state();
    const QJsonObject json{
        {QStringLiteral("format"), QStringLiteral("locostudio-shape-ranking")},
        {QStringLiteral("version"), 1},
        {QStringLiteral("tool"), QStringLiteral("loco " LOCO_VERSION)},
        {QStringLiteral("method"), QString::fromLatin1(kDefaultMethod.data(), qsizetype(kDefaultMethod.size()))},
        {QStringLiteral("seed"), QString::number(search.settings().seed)},
        {QStringLiteral("settings"), state.value(QStringLiteral("settings"))},
        {QStringLiteral("limits"), state.value(QStringLiteral("limits"))},
        {QStringLiteral("plan"), state.value(QStringLiteral("plan"))},
        {QStringLiteral("finished"), finished},
        {QStringLiteral("elapsed_seconds"), state.value(QStringLiteral("elapsed_seconds"))},
        {QStringLiteral("shapes"), shapes},
    };
    if (auto saved = writeFileAtomically(path(dir, QStringLiteral("ranking.csv")), csv.toUtf8()); !saved)
        return saved;
    return writeFileAtomically(path(dir, QStringLiteral("ranking.json")), QJsonDocument(json).toJson());
}

Result<void> writeGallery(const QString &dir, const ShapeSearch &search, bool finished)
{
    const std::vector<const ShapeResult *> ranking = search.ranking();
    OffscreenRenderer renderer(kThumbWidth, kThumbHeight);
    if (!renderer.isValid())
        return plainError("cannot render thumbnails: " + renderer.lastError());
    for (const ShapeResult *s : ranking) {
        auto png = thumbnail(*s, renderer);
        if (!png)
            return png.error();
        if (auto saved = writeFileAtomically(path(dir, shapeName(*s) + QStringLiteral(".png")), *png); !saved)
            return saved;
    }

    const ShapeSearchSettings &settings = search.settings();
    const bool failures = settings.failures == "single";
    double best = 0, bestDx = 0;
    std::map<long long, int> perBudget;
    for (const ShapeResult *s : ranking) {
        best = std::max(best, s->score);
        bestDx = std::max(bestDx, s->healthyDx);
        ++perBudget[s->budget];
    }
    QString budgets;
    for (const auto &[budget, count] : perBudget)
        budgets += QStringLiteral("<li>%1 shape%2 at a budget of %3 true evaluations</li>")
                       .arg(count)
                       .arg(count == 1 ? QString() : QStringLiteral("s"))
                       .arg(budget);

    QString cards;
    int rank = 0;
    for (const ShapeResult *s : ranking) {
        ++rank;
        const QString name = shapeName(*s);
        QString failure;
        if (failures && s->worstFailureDx)
            failure = QStringLiteral("<div>worst failure %1: Δx %2 m</div>%3")
                          .arg(html(s->worstFailure), number(*s->worstFailureDx, 3),
                               bar(*s->worstFailureDx, bestDx, "#c0392b"));
        cards += QStringLiteral("<figure class=\"card%1\"><a href=\"%2.gait.json\"><img src=\"%2.png\" width=\"%3\" "
                                "height=\"%4\" alt=\"%2\"></a><figcaption><b>#%5 %2</b> <code>%6</code>"
                                "<div>score %7</div>%8<div>healthy Δx %9 m</div>%10%11"
                                "<div class=\"small\">%12 modules · %13 evaluations (budget %14) · gen %15 · %16%17</div>"
                                "<div class=\"small\"><a href=\"%2.grid\">grid</a> · <a href=\"%2.gait.json\">gait</a>"
                                "</div></figcaption></figure>\n")
                     .arg(s->dropped ? QStringLiteral(" dropped") : QString(), name)
                     .arg(kThumbWidth)
                     .arg(kThumbHeight)
                     .arg(rank)
                     .arg(keyLine(s->key).toHtmlEscaped(), number(s->score, 4), bar(s->score, best, "#2e86c1"),
                          number(s->healthyDx, 3), bar(s->healthyDx, bestDx, "#27ae60"), failure)
                     .arg(s->organism.moduleCount())
                     .arg(s->evaluations)
                     .arg(s->budget)
                     .arg(s->generation)
                     .arg(html(s->origin), s->dropped ? QStringLiteral(" · dropped (does not move)") : QString());
    }
    const QString page =
        QStringLiteral("<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\"><title>Shapes of up to %1 "
                       "modules</title>\n<style>body{font-family:sans-serif;margin:1.5em}"
                       ".grid{display:flex;flex-wrap:wrap;gap:12px}.card{margin:0;border:1px solid #ccc;padding:6px;"
                       "width:%2px;font-size:13px}.card img{display:block;background:#dde}.dropped{opacity:.55}"
                       ".small{color:#555;font-size:11px}code{white-space:pre}</style></head><body>\n"
                       "<h1>Shapes of up to %1 modules</h1>\n<p>%3 shapes scored, %4 true evaluations, %5 promotions, "
                       "%6 generations (%7)%8. Score: %9. Budgets %10. Seed %11; loco %12.</p>\n<ul>%13</ul>\n"
                       "<div class=\"grid\">\n%14</div>\n<p class=\"small\">ranking.csv and ranking.json hold the "
                       "same ranking; search.json continues the search (loco shapes --resume).</p></body></html>\n")
            .arg(settings.modules)
            .arg(kThumbWidth + 12)
            .arg(ranking.size())
            .arg(search.evaluationsDone())
            .arg(search.promotions())
            .arg(search.generation())
            .arg(search.exhaustive() ? QStringLiteral("every robot enumerated") : QStringLiteral("evolutionary"),
                 finished ? QString() : QStringLiteral(", stopped before its end"),
                 failures ? QStringLiteral("%1 × healthy + %2 × %3 over single stuck-at-0 failures (Eq. 4.1)")
                                .arg(1 - settings.failureWeight)
                                .arg(settings.failureWeight)
                                .arg(settings.worstFailure ? QStringLiteral("worst") : QStringLiteral("mean"))
                          : QStringLiteral("Eq. 4.1 of the healthy robot"),
                 [&] {
                     QString levels;
                     for (const long long b : search.levels())
                         levels += (levels.isEmpty() ? QString() : QStringLiteral(", ")) + QString::number(b);
                     return levels;
                 }(),
                 QString::number(settings.seed), QStringLiteral(LOCO_VERSION), budgets, cards);
    return writeFileAtomically(path(dir, QStringLiteral("index.html")), page.toUtf8());
}

} // namespace loco::cli
