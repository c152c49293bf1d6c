// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <QDialog>

class QTextBrowser;

namespace loco {

// Help ▸ User Guide (F1): the short guide of docs/guide/, embedded in the
// program, in the studio's current language.
class UserGuide final : public QDialog
{
    Q_OBJECT
    Q_DISABLE_COPY_MOVE(UserGuide)

public:
    explicit UserGuide(QWidget *parent = nullptr);

    // Shows the guide in `language` ("en", "cs"; English when there is no
    // guide in it).
    void showLanguage(const QString &language);
    QString markdown() const { return m_markdown; }

    // The embedded guide's text, empty if there is none in that language.
    static QString guideText(const QString &language);

private:
    QTextBrowser *m_browser;
    QString m_markdown;
};

} // namespace loco
