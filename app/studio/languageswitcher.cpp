// SPDX-License-Identifier: GPL-3.0-or-later
#include "languageswitcher.h"

#include <QCoreApplication>
#include <QLibraryInfo>
#include <QLocale>

namespace loco {

LanguageSwitcher::LanguageSwitcher(QObject *parent) : QObject(parent) {}

LanguageSwitcher::~LanguageSwitcher()
{
    uninstall();
}

QString LanguageSwitcher::initialLanguage(const QString &saved)
{
    if (availableLanguages().contains(saved))
        return saved;
    return QLocale::system().language() == QLocale::Czech ? QStringLiteral("cs") : QStringLiteral("en");
}

void LanguageSwitcher::uninstall()
{
    if (!m_installed)
        return;
    QCoreApplication::removeTranslator(&m_appTranslator);
    QCoreApplication::removeTranslator(&m_qtTranslator);
    m_installed = false;
}

bool LanguageSwitcher::setLanguage(const QString &code)
{
    if (!availableLanguages().contains(code))
        return false;
    if (m_chosen && code == m_language)
        return true;
    m_chosen = true;
    uninstall();
    m_language = QStringLiteral("en");
    if (code == QLatin1String("en")) {
        // The source texts, with English plural forms ("%n module(s)" says
        // "1 module", "2 modules"); without them the texts still read.
        if (m_appTranslator.load(QStringLiteral(":/i18n/locostudio_en"))) {
            QCoreApplication::installTranslator(&m_appTranslator);
            m_installed = true;
        }
        return true;
    }
    if (!m_appTranslator.load(QStringLiteral(":/i18n/locostudio_") + code))
        return false;
    // Qt's own dialogs (file dialog, message box buttons); optional.
    const bool qtLoaded = m_qtTranslator.load(QStringLiteral("qtbase_") + code,
                                              QLibraryInfo::path(QLibraryInfo::TranslationsPath));
    if (qtLoaded)
        QCoreApplication::installTranslator(&m_qtTranslator);
    QCoreApplication::installTranslator(&m_appTranslator);
    m_installed = true;
    m_language = code;
    return true;
}

} // namespace loco
