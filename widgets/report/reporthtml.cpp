// SPDX-License-Identifier: GPL-3.0-or-later
#include "reporthtml.h"

#include "reportfigure.h"

#include <cmath>

namespace loco {

namespace {

const char *const kStyle =
    "body{font-family:sans-serif;max-width:1000px;margin:2em auto;padding:0 1em;color:#222}"
    "h1{font-size:1.6em}h2{font-size:1.3em;margin-top:2em;border-bottom:1px solid #ccc}h3{font-size:1.1em}"
    "table{border-collapse:collapse;margin:.5em 0 1.5em;font-size:.9em}"
    "th,td{border:1px solid #ccc;padding:.2em .5em;text-align:left}th{background:#f0f0f0}"
    "caption{text-align:left;font-weight:bold;padding:.3em 0}"
    "figure{margin:1em 0}figure img{max-width:100%;border:1px solid #ddd}figcaption{font-size:.9em;color:#444}"
    ".notice{background:#fff4d6;border:1px solid #e0b84c;padding:.6em}pre{background:#f7f7f7;padding:.6em;overflow:auto}";

QString escaped(const QString &text)
{
    return text.toHtmlEscaped();
}

} // namespace

ReportHtml::ReportHtml(const QString &title) : m_title(title) {}

void ReportHtml::heading(const QString &text)
{
    m_body += QStringLiteral("<h2>") + escaped(text) + QStringLiteral("</h2>\n");
}

void ReportHtml::subheading(const QString &text)
{
    m_body += QStringLiteral("<h3>") + escaped(text) + QStringLiteral("</h3>\n");
}

void ReportHtml::paragraph(const QString &text)
{
    m_body += QStringLiteral("<p>") + escaped(text) + QStringLiteral("</p>\n");
}

void ReportHtml::notice(const QString &text)
{
    m_body += QStringLiteral("<p class=\"notice\">") + escaped(text) + QStringLiteral("</p>\n");
}

void ReportHtml::table(const QString &caption, const QStringList &header, const std::vector<QStringList> &rows,
                       bool collapsed)
{
    QString html;
    if (collapsed)
        html += QStringLiteral("<details><summary>") + escaped(caption) + QStringLiteral(" (%1 rows)</summary>\n").arg(rows.size());
    html += QStringLiteral("<table>");
    if (!caption.isEmpty() && !collapsed)
        html += QStringLiteral("<caption>") + escaped(caption) + QStringLiteral("</caption>");
    html += QStringLiteral("\n<tr>");
    for (const QString &h : header)
        html += QStringLiteral("<th>") + escaped(h) + QStringLiteral("</th>");
    html += QStringLiteral("</tr>\n");
    for (const QStringList &row : rows) {
        html += QStringLiteral("<tr>");
        for (const QString &cell : row)
            html += QStringLiteral("<td>") + escaped(cell) + QStringLiteral("</td>");
        html += QStringLiteral("</tr>\n");
    }
    html += QStringLiteral("</table>\n");
    if (collapsed)
        html += QStringLiteral("</details>\n");
    m_body += html;
}

void ReportHtml::preformatted(const QString &summary, const QString &text)
{
    m_body += QStringLiteral("<details><summary>") + escaped(summary) + QStringLiteral("</summary><pre>") + escaped(text)
              + QStringLiteral("</pre></details>\n");
}

void ReportHtml::figure(const ReportFigure &figure)
{
    m_body += QStringLiteral("<figure id=\"") + escaped(figure.name) + QStringLiteral("\"><img alt=\"")
              + escaped(figure.caption) + QStringLiteral("\" src=\"data:image/png;base64,")
              + QString::fromLatin1(figure.png.toBase64()) + QStringLiteral("\"><figcaption>") + escaped(figure.caption)
              + QStringLiteral(" — figures/") + escaped(figure.name) + QStringLiteral(".png, figures/")
              + escaped(figure.name) + QStringLiteral(".svg</figcaption></figure>\n");
}

QString ReportHtml::toHtml() const
{
    return QStringLiteral("<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\"><title>") + escaped(m_title)
           + QStringLiteral("</title><style>") + QString::fromLatin1(kStyle) + QStringLiteral("</style></head>\n<body>\n<h1>")
           + escaped(m_title) + QStringLiteral("</h1>\n") + m_body + QStringLiteral("</body></html>\n");
}

QString ReportHtml::number(double value, int digits)
{
    if (std::isnan(value))
        return QString();
    return QString::number(value, 'g', digits);
}

} // namespace loco
