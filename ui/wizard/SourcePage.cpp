#include "ui/ProjectDocument.h"
#include "ui/wizard/SourcePage.h"

#include "core/Error.h"
#include "core/face/FramingHints.h"
#include "core/io/LiveSource.h"
#include "ui/ImageConvert.h"
#include "ui/ProgressTask.h"
#include "ui/StudioPrompts.h"
#include "ui/wizard/TrainingWizard.h"
#include "ui/wizard/WizardSession.h"

#include <QButtonGroup>
#include <QCheckBox>
#include <QFileInfo>
#include <QGridLayout>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QRadioButton>
#include <QVBoxLayout>

#include <chrono>

namespace coart::ui {

namespace {

using Source = WizardSession::Source;

QString q(const std::string& s) { return QString::fromStdString(s); }

} // namespace

SourcePage::SourcePage(TrainingWizard& wizard) : wizard_(wizard)
{
    setTitle(tr("Where do the clips come from?"));
    setSubTitle(tr("Record each gesture with a camera or a live stream, or use footage you already have."));
    kind_ = new QButtonGroup(this);
    auto* layout = new QVBoxLayout(this);
    const std::pair<Source, QString> kinds[] = {
        {Source::Camera, tr("A &camera (recorded on each page, with a countdown)")},
        {Source::Stream, tr("A &live stream (a GStreamer pipeline, recorded on each page)")},
        {Source::Videos, tr("A &video per gesture")},
        {Source::LongVideo, tr("&One long video, with the in and out of each gesture marked in it")},
        {Source::ImageFolders, tr("A folder of &images per gesture")},
    };
    for (const auto& [kind, text] : kinds) {
        auto* b = new QRadioButton(text);
        b->setObjectName(QString("source_") + WizardSession::sourceName(kind));
        kind_->addButton(b, static_cast<int>(kind));
        layout->addWidget(b);
        if (kind == Source::Stream) {
            live_ = new QLineEdit;
            live_->setObjectName("liveSpec");
            live_->setPlaceholderText("gst:videotestsrc is-live=true ! videoconvert ! video/x-raw,format=BGR ! appsink");
            testLive_ = new QPushButton(tr("&Test the picture"));
            testLive_->setObjectName("testLive");
            auto* row = new QGridLayout;
            row->setContentsMargins(24, 0, 0, 0);
            row->addWidget(live_, 0, 0);
            row->addWidget(testLive_, 0, 1);
            liveView_ = new QLabel;
            liveView_->setObjectName("liveTestFrame");
            liveView_->setFixedHeight(0);
            liveHint_ = new QLabel;
            liveHint_->setObjectName("liveHints");
            liveHint_->setWordWrap(true);
            row->addWidget(liveView_, 1, 0, 1, 2);
            row->addWidget(liveHint_, 2, 0, 1, 2);
            layout->addLayout(row);
        }
        if (kind == Source::LongVideo) {
            longVideo_ = new QLineEdit;
            longVideo_->setObjectName("longVideo");
            longVideo_->setPlaceholderText(tr("The long video"));
            chooseLong_ = new QPushButton(tr("C&hoose…"));
            chooseLong_->setObjectName("chooseLongVideo");
            auto* row = new QGridLayout;
            row->setContentsMargins(24, 0, 0, 0);
            row->addWidget(longVideo_, 0, 0);
            row->addWidget(chooseLong_, 0, 1);
            layout->addLayout(row);
        }
    }
    markers_ = new QCheckBox(tr("The actor wears the &head-frame markers (paper §4); otherwise dlib's 68 landmarks "
                                "find the face"));
    markers_->setObjectName("markers");
    layout->addSpacing(12);
    layout->addWidget(markers_);
    layout->addStretch(1);
    kind_->button(static_cast<int>(Source::Videos))->setChecked(true);

    connect(kind_, &QButtonGroup::idToggled, this, [this](int, bool on) {
        if (on)
            updateControls();
    });
    connect(longVideo_, &QLineEdit::textChanged, this, &SourcePage::completeChanged);
    connect(live_, &QLineEdit::textChanged, this, &SourcePage::completeChanged);
    connect(chooseLong_, &QPushButton::clicked, this, [this] {
        const QString f = wizard_.prompts().openFile(tr("The long video"),
                                                     tr("Videos (*.mp4 *.mkv *.avi *.mov *.webm);;All files (*)"));
        if (!f.isEmpty())
            longVideo_->setText(f);
    });
    connect(testLive_, &QPushButton::clicked, this, &SourcePage::testLiveSource);
}

void SourcePage::initializePage()
{
    const WizardSession& s = wizard_.session();
    kind_->button(static_cast<int>(s.source))->setChecked(true);
    longVideo_->setText(q(s.longVideo));
    live_->setText(q(s.liveSpec));
    markers_->setChecked(s.markers);
    updateControls();
}

void SourcePage::updateControls()
{
    const auto kind = static_cast<Source>(kind_->checkedId());
    const bool isLive = kind == Source::Camera || kind == Source::Stream;
    longVideo_->setEnabled(kind == Source::LongVideo);
    chooseLong_->setEnabled(kind == Source::LongVideo);
    live_->setEnabled(kind == Source::Stream);
    testLive_->setEnabled(isLive);
    if (kind == Source::Camera && live_->text().isEmpty())
        live_->setPlaceholderText("camera");
    emit completeChanged();
}

bool SourcePage::isComplete() const
{
    const auto kind = static_cast<Source>(kind_->checkedId());
    if (kind == Source::LongVideo)
        return !longVideo_->text().trimmed().isEmpty();
    if (kind == Source::Stream)
        return !live_->text().trimmed().isEmpty();
    return true;
}

bool SourcePage::validatePage()
{
    WizardSession& s = wizard_.session();
    const auto kind = static_cast<Source>(kind_->checkedId());
    if (kind == Source::LongVideo && !QFileInfo(longVideo_->text().trimmed()).isFile()) {
        wizard_.prompts().showError(tr("The long video"), tr("%1: no such video").arg(longVideo_->text().trimmed()));
        return false;
    }
    s.source = kind;
    s.longVideo = kind == Source::LongVideo ? longVideo_->text().trimmed().toStdString() : std::string();
    s.liveSpec = kind == Source::Camera ? (live_->text().trimmed().isEmpty() ? "camera" : live_->text().trimmed().toStdString())
                 : kind == Source::Stream ? live_->text().trimmed().toStdString()
                                          : std::string();
    s.markers = markers_->isChecked();
    try {
        s.saveState();
    } catch (const std::exception& e) {
        wizard_.prompts().showError(tr("Cannot save the session"), QString::fromStdString(e.what()));
        return false;
    }
    return true;
}

void SourcePage::testLiveSource()
{
    const auto kind = static_cast<Source>(kind_->checkedId());
    const std::string spec = kind == Source::Camera && live_->text().trimmed().isEmpty()
                                 ? std::string("camera")
                                 : live_->text().trimmed().toStdString();
    const std::string aligner = markers_->isChecked() ? "markers" : "landmarks";
    cv::Mat frame;
    std::vector<std::string> hints;
    ProgressTask task(this, tr("Looking at the picture…"));
    const ProgressTask::Result r = task.run([&](const StepProgress& progress) {
        const std::unique_ptr<LiveSource> source = openLiveSource(spec);
        const std::unique_ptr<FaceAligner> align = createAligner(aligner);
        // A second of frames: the aligner tracks from one to the next, as it will while recording.
        const auto start = std::chrono::steady_clock::now();
        AlignedFace face;
        while (std::chrono::steady_clock::now() - start < std::chrono::seconds(1) && source->read(frame)) {
            face = align->align(frame);
            reportStep(progress, 0, 0, "the live picture");
        }
        hints = framingHints(frame, face);
    });
    if (r.outcome == ProgressTask::Outcome::Cancelled)
        return;
    if (r.outcome == ProgressTask::Outcome::Failed) {
        liveHint_->setText(QString("<span style='color:#b00'>%1</span>").arg(r.error.toHtmlEscaped()));
        return;
    }
    liveView_->setFixedHeight(160);
    liveView_->setPixmap(QPixmap::fromImage(toQImage(frame).scaledToHeight(156)));
    QStringList lines;
    for (const auto& h : hints)
        lines << q(h);
    liveHint_->setText(lines.isEmpty() ? QString("<span style='color:#070'>✔ %1</span>").arg(tr("Face found: ready to record."))
                                       : QString("<span style='color:#b60'>⚠ %1</span>").arg(lines.join("; ").toHtmlEscaped()));
}

} // namespace coart::ui
