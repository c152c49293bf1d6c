// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <QObject>
#include <QString>
#include <QTranslator>

namespace loco {

// Installs the translators of one UI language at a time; Qt then sends every
// widget a LanguageChange event so windows retranslate without a restart.
class LanguageSwitcher final : public QObject
{
    Q_OBJECT
    Q_DISABLE_COPY_MOVE(LanguageSwitcher)

public:
    explicit LanguageSwitcher(QObject *parent = nullptr);
    ~LanguageSwitcher() override;

    // "en" (the source language) or "cs"; false if the language is unknown
    // or its translation could not be loaded (English then stays in force).
    bool setLanguage(const QString &code);
    QString language() const { return m_language; }

    static QStringList availableLanguages() { return {QStringLiteral("en"), QStringLiteral("cs")}; }
    // The language to start in: the saved choice, else the system's if we have it.
    static QString initialLanguage(const QString &saved);

private:
    void uninstall();

    QString m_language = QStringLiteral("en");
    bool m_chosen = false; // English's plural forms load on the first setLanguage("en")
    QTranslator m_appTranslator;
    QTranslator m_qtTranslator;
    bool m_installed = false;
};

} // namespace loco
