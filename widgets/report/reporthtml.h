// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

// A self-contained HTML page built section by section: inline style, tables
// inline, figures embedded as base64 PNG (no file the page depends on).

#include <QString>
#include <QStringList>

#include <vector>

namespace loco {

struct ReportFigure;

class ReportHtml final
{
public:
    explicit ReportHtml(const QString &title);

    void heading(const QString &text);
    void subheading(const QString &text);
    void paragraph(const QString &text); // plain text, escaped
    void notice(const QString &text);    // a highlighted paragraph (partial study)
    // A table with a caption; `collapsed` puts it in a <details> element.
    void table(const QString &caption, const QStringList &header, const std::vector<QStringList> &rows,
               bool collapsed = false);
    void preformatted(const QString &summary, const QString &text);
    // The figure's PNG inline, its caption, and the names of its PNG and SVG files.
    void figure(const ReportFigure &figure);

    QString toHtml() const;

    // A number with `digits` significant digits; "" for NaN.
    static QString number(double value, int digits = 4);

private:
    QString m_title;
    QString m_body;
};

} // namespace loco
