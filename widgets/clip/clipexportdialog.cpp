// SPDX-License-Identifier: GPL-3.0-or-later
#include "clipexportdialog.h"

#include "render/clipencoder.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDialogButtonBox>
#include <QDir>
#include <QDoubleSpinBox>
#include <QFileDialog>
#include <QFileInfo>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QProgressBar>
#include <QPushButton>
#include <QSpinBox>
#include <QStandardPaths>
#include <QVBoxLayout>

#include <algorithm>
#include <cmath>

namespace loco {

namespace {

// Combo index <-> extension; the extension is the truth, the combo follows.
constexpr int kGifIndex = 0;
constexpr int kMp4Index = 1;
constexpr double kDefaultSeconds = 10.0;
constexpr int kDefaultFps = 25;

QString defaultFileName(const Organism &organism)
{
    QString dir = QStandardPaths::writableLocation(QStandardPaths::MoviesLocation);
    if (dir.isEmpty() || !QFileInfo(dir).isDir())
        dir = QDir::homePath();
    QString name = QString::fromStdString(organism.name()).trimmed();
    if (name.isEmpty())
        name = QStringLiteral("clip");
    return QDir(dir).filePath(name + QStringLiteral(".gif"));
}

} // namespace

ClipExportDialog::ClipExportDialog(Organism organism, Gait gait, FailureScenario failures, SimConfig config,
                                   Camera camera, QSize viewSize, QWidget *parent)
    : QDialog(parent), m_organism(std::move(organism)), m_gait(std::move(gait)), m_failures(std::move(failures)),
      m_config(config), m_camera(camera)
{
    setWindowTitle(tr("Export Clip"));

    m_file = new QLineEdit(this);
    auto *browseButton = new QPushButton(tr("Browse…"), this);
    auto *fileRow = new QHBoxLayout;
    fileRow->addWidget(m_file, 1);
    fileRow->addWidget(browseButton);

    m_format = new QComboBox(this);
    m_format->insertItem(kGifIndex, tr("Animated GIF (.gif)"));
    m_format->insertItem(kMp4Index, tr("MP4 video, H.264 (.mp4)"));

    m_seconds = new QDoubleSpinBox(this);
    m_seconds->setRange(0.1, 600.0);
    m_seconds->setDecimals(1);
    m_seconds->setSingleStep(1.0);
    m_seconds->setSuffix(tr(" s"));
    const double gaitSeconds = std::isfinite(m_gait.duration) && m_gait.duration > 0 ? m_gait.duration
                                                                                      : kDefaultSeconds;
    m_seconds->setValue(std::min(gaitSeconds, kDefaultSeconds));

    m_fps = new QSpinBox(this);
    m_fps->setRange(1, 60);
    m_fps->setValue(kDefaultFps);

    const QSize size = defaultSize(viewSize);
    m_width = new QSpinBox(this);
    m_width->setRange(16, 4096);
    m_width->setValue(size.width());
    m_width->setSuffix(tr(" px"));
    m_height = new QSpinBox(this);
    m_height->setRange(16, 4096);
    m_height->setValue(size.height());
    m_height->setSuffix(tr(" px"));
    auto *sizeRow = new QHBoxLayout;
    sizeRow->addWidget(m_width);
    sizeRow->addWidget(new QLabel(tr("×"), this));
    sizeRow->addWidget(m_height);
    sizeRow->addStretch(1);

    m_follow = new QCheckBox(tr("Camera follows the robot"), this);
    m_follow->setChecked(true);

    // Rows holding a layout get no buddy from QFormLayout: give them one, so
    // their mnemonic works instead of showing a literal "&".
    const auto label = [this](const QString &text, QWidget *buddy) {
        auto *l = new QLabel(text, this);
        l->setBuddy(buddy);
        return l;
    };
    auto *form = new QFormLayout;
    form->addRow(label(tr("&File:"), m_file), fileRow);
    form->addRow(tr("F&ormat:"), m_format);
    form->addRow(tr("&Length:"), m_seconds);
    form->addRow(tr("Frames per &second:"), m_fps);
    form->addRow(label(tr("Si&ze:"), m_width), sizeRow);
    form->addRow(QString(), m_follow);

    m_progress = new QProgressBar(this);
    m_progress->setRange(0, 1);
    m_progress->setValue(0);
    m_status = new QLabel(this);
    m_status->setWordWrap(true);
    m_status->setTextInteractionFlags(Qt::TextSelectableByMouse);

    m_buttons = new QDialogButtonBox(this);
    m_exportButton = m_buttons->addButton(tr("&Export"), QDialogButtonBox::ActionRole);
    m_exportButton->setDefault(true);
    m_cancelButton = m_buttons->addButton(QDialogButtonBox::Cancel);

    auto *layout = new QVBoxLayout(this);
    layout->addLayout(form);
    layout->addWidget(m_progress);
    layout->addWidget(m_status);
    layout->addWidget(m_buttons);

    connect(browseButton, &QPushButton::clicked, this, &ClipExportDialog::browse);
    connect(m_file, &QLineEdit::textChanged, this, &ClipExportDialog::fileNameEdited);
    connect(m_format, &QComboBox::activated, this, &ClipExportDialog::formatChosen);
    connect(m_exportButton, &QPushButton::clicked, this, &ClipExportDialog::startExport);
    connect(m_cancelButton, &QPushButton::clicked, this, &ClipExportDialog::cancelOrClose);

    setFileName(defaultFileName(m_organism));
    if (!ClipEncoder::isAvailable()) {
        m_status->setText(tr("ffmpeg not found: install Debian's ffmpeg to export clips."));
        m_exportButton->setEnabled(false);
    }
}

ClipExportDialog::~ClipExportDialog() = default; // the job cancels and joins

QSize ClipExportDialog::defaultSize(QSize viewSize)
{
    if (viewSize.width() < 16 || viewSize.height() < 16)
        viewSize = QSize(640, 480);
    const QSize capped = viewSize.boundedTo(kMaxDefaultSize) == viewSize
                             ? viewSize
                             : viewSize.scaled(kMaxDefaultSize, Qt::KeepAspectRatio);
    return capped.expandedTo(QSize(16, 16));
}

ClipSettings ClipExportDialog::settings() const
{
    ClipSettings s;
    s.fileName = m_file->text().trimmed();
    s.seconds = m_seconds->value();
    s.fps = m_fps->value();
    s.width = m_width->value();
    s.height = m_height->value();
    s.follow = m_follow->isChecked();
    return s;
}

void ClipExportDialog::setFileName(const QString &fileName)
{
    m_file->setText(fileName);
}

bool ClipExportDialog::isExporting() const
{
    return m_job && m_job->isRunning();
}

void ClipExportDialog::browse()
{
    const QString gif = tr("Animated GIF (*.gif)");
    const QString mp4 = tr("MP4 video (*.mp4)");
    QString filter = m_format->currentIndex() == kMp4Index ? mp4 : gif;
    const QString path =
        QFileDialog::getSaveFileName(this, tr("Export Clip"), m_file->text(), gif + QStringLiteral(";;") + mp4, &filter);
    if (path.isEmpty())
        return;
    // The dialog may return a name without the extension the filter implies.
    if (ClipEncoder::formatFor(path.toStdString()))
        setFileName(path);
    else
        setFileName(path + (filter == mp4 ? QStringLiteral(".mp4") : QStringLiteral(".gif")));
}

void ClipExportDialog::fileNameEdited()
{
    const auto format = ClipEncoder::formatFor(m_file->text().trimmed().toStdString());
    if (format)
        m_format->setCurrentIndex(*format == ClipEncoder::Format::Mp4 ? kMp4Index : kGifIndex);
    if (!isExporting())
        m_exportButton->setEnabled(format.has_value() && ClipEncoder::isAvailable());
}

void ClipExportDialog::formatChosen(int index)
{
    // Picking a format rewrites the extension, so file and format agree.
    const QString wanted = index == kMp4Index ? QStringLiteral("mp4") : QStringLiteral("gif");
    QString name = m_file->text().trimmed();
    const QFileInfo info(name);
    if (info.suffix().compare(wanted, Qt::CaseInsensitive) == 0)
        return;
    if (ClipEncoder::formatFor(name.toStdString()))
        name.chop(info.suffix().size() + 1);
    setFileName(name + QLatin1Char('.') + wanted);
}

void ClipExportDialog::setExporting(bool exporting)
{
    for (QWidget *w : std::initializer_list<QWidget *>{m_file, m_format, m_seconds, m_fps, m_width, m_height, m_follow})
        w->setEnabled(!exporting);
    m_exportButton->setEnabled(!exporting);
    if (!exporting)
        fileNameEdited();
}

void ClipExportDialog::startExport()
{
    if (isExporting())
        return;
    const ClipSettings s = settings();
    if (!ClipEncoder::formatFor(s.fileName.toStdString())) {
        m_status->setText(tr("The file name must end in .gif or .mp4."));
        return;
    }
    m_done = false;
    m_cancelButton->setText(tr("Cancel"));
    // The previous job has delivered its last signal; replacing it joins
    // its (finished) thread.
    m_job = std::make_unique<ClipExportJob>(m_organism, m_gait, m_failures, m_config, m_camera, s);
    connect(m_job.get(), &ClipExportJob::progress, this, &ClipExportDialog::showProgress);
    connect(m_job.get(), &ClipExportJob::finished, this, &ClipExportDialog::onFinished);
    connect(m_job.get(), &ClipExportJob::cancelled, this, &ClipExportDialog::onCancelled);
    connect(m_job.get(), &ClipExportJob::failed, this, &ClipExportDialog::onFailed);
    m_progress->setRange(0, std::max(1, m_job->expectedFrames()));
    m_progress->setValue(0);
    m_status->setText(tr("Rendering…"));
    setExporting(true);
    if (!m_job->start())
        setExporting(false);
}

void ClipExportDialog::cancelOrClose()
{
    if (m_done) {
        accept();
        return;
    }
    if (isExporting()) {
        m_status->setText(tr("Cancelling…"));
        m_job->cancel();
        return;
    }
    QDialog::reject();
}

void ClipExportDialog::reject()
{
    // Esc or the window's close button: stop the work, then close.
    if (m_job) {
        m_job->cancel();
        m_job->wait();
    }
    QDialog::reject();
}

void ClipExportDialog::showProgress(int done, int total)
{
    m_progress->setRange(0, std::max(1, total));
    m_progress->setValue(std::min(done, total));
    if (done >= total)
        m_status->setText(tr("Encoding with ffmpeg…"));
    else
        m_status->setText(tr("Rendering frame %1 of %2…").arg(done).arg(total));
}

void ClipExportDialog::onFinished(const QString &fileName, int frames)
{
    setExporting(false);
    m_progress->setValue(m_progress->maximum());
    // The dialog stays open to say where the clip went; Close ends it.
    m_status->setText(tr("Saved %n frame(s) to %1.", nullptr, frames).arg(QDir::toNativeSeparators(fileName)));
    m_done = true;
    m_cancelButton->setText(tr("Close"));
    Q_EMIT exported(fileName);
}

void ClipExportDialog::onCancelled()
{
    setExporting(false);
    m_progress->setValue(0);
    m_status->setText(tr("Cancelled: no file was written or changed."));
}

void ClipExportDialog::onFailed(const QString &message)
{
    setExporting(false);
    m_progress->setValue(0);
    m_status->setText(message);
}

} // namespace loco
