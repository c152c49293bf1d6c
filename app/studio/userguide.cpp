// SPDX-License-Identifier: GPL-3.0-or-later
#include "userguide.h"

#include <QDialogButtonBox>
#include <QFile>
#include <QTextBrowser>
#include <QVBoxLayout>

namespace loco {

UserGuide::UserGuide(QWidget *parent) : QDialog(parent), m_browser(new QTextBrowser(this))
{
    m_browser->setOpenExternalLinks(true);
    auto *buttons = new QDialogButtonBox(QDialogButtonBox::Close, this);
    connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
    auto *layout = new QVBoxLayout(this);
    layout->addWidget(m_browser, 1);
    layout->addWidget(buttons);
    resize(720, 640);
}

QString UserGuide::guideText(const QString &language)
{
    QFile file(QStringLiteral(":/help/user-guide.%1.md").arg(language));
    return file.open(QIODevice::ReadOnly) ? QString::fromUtf8(file.readAll()) : QString();
}

void UserGuide::showLanguage(const QString &language)
{
    m_markdown = guideText(language);
    if (m_markdown.isEmpty())
        m_markdown = guideText(QStringLiteral("en"));
    m_browser->setMarkdown(m_markdown);
    setWindowTitle(tr("LocoStudio User Guide"));
}

} // namespace loco
