#include "ui/ProjectDocument.h"
#include "ui/wizard/ClipCapture.h"

#include "core/Error.h"
#include "core/io/LiveSource.h"
#include "core/model/SpeechGesture.h"
#include "core/pipeline/ClipWriter.h"
#include "ui/ProgressTask.h"
#include "ui/StudioPrompts.h"
#include "ui/wizard/FramingView.h"
#include "ui/wizard/VideoScrubber.h"
#include "ui/wizard/WizardSession.h"

#include <QDoubleSpinBox>
#include <QFileInfo>
#include <QHBoxLayout>
#include <QLabel>
#include <QPushButton>
#include <QVBoxLayout>

#include <chrono>
#include <mutex>

namespace coart::ui {

namespace {

QString q(const std::string& s) { return QString::fromStdString(s); }

/// A gesture's name as the actor reads it: "smile", "smile + cheek-pinch", "neutral face".
QString spoken(const std::string& gesture)
{
    if (gesture == kSpeechGesture)
        return QObject::tr("sentence read aloud");
    return gesture == "neutral" ? QObject::tr("neutral face") : q(gesture).replace("+", " + ");
}

} // namespace

ClipCapture::ClipCapture(WizardSession& session, const StudioPrompts& prompts, const std::string& gesture,
                         QWidget* parent)
    : QWidget(parent), session_(session), prompts_(prompts), gesture_(gesture)
{
    choose_ = new QPushButton(tr("&Choose…"));
    choose_->setObjectName("chooseClip");
    scrubber_ = new VideoScrubber;
    framing_ = new FramingView;
    framing_->setObjectName("livePreview");
    framing_->setMinimumSize(320, 220);
    seconds_ = new QDoubleSpinBox;
    seconds_->setObjectName("recordSeconds");
    seconds_->setRange(1, 30);
    seconds_->setValue(gesture == "neutral" ? 4 : gesture == kSpeechGesture ? 7 : 3); // two sentences take ≈ 5 s
    seconds_->setSuffix(tr(" s"));
    store_ = new QPushButton;
    store_->setObjectName("storeClip");
    status_ = new QLabel;
    status_->setObjectName("clipStatus");
    status_->setWordWrap(true);
    check_label_ = new QLabel;
    check_label_->setObjectName("checkResult");
    check_label_->setWordWrap(true);

    auto* buttons = new QHBoxLayout;
    buttons->addWidget(choose_);
    buttons->addWidget(seconds_);
    buttons->addStretch(1);
    buttons->addWidget(store_);
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->addWidget(scrubber_, 1);
    layout->addWidget(framing_, 1);
    layout->addLayout(buttons);
    layout->addWidget(status_);
    layout->addWidget(check_label_);

    connect(choose_, &QPushButton::clicked, this, &ClipCapture::choose);
    connect(store_, &QPushButton::clicked, this, [this] { store(); });
    refresh();
}

void ClipCapture::setGesture(const std::string& gesture)
{
    gesture_ = gesture;
    check_.reset();
    check_label_->clear();
    refresh();
}

void ClipCapture::setRecordSeconds(double seconds) { seconds_->setValue(seconds); }

bool ClipCapture::live() const
{
    return session_.source == WizardSession::Source::Camera || session_.source == WizardSession::Source::Stream;
}

void ClipCapture::refresh()
{
    using S = WizardSession::Source;
    const bool isLive = live();
    scrubber_->setVisible(!isLive);
    framing_->setVisible(isLive);
    seconds_->setVisible(isLive);
    choose_->setVisible(session_.source == S::Videos || session_.source == S::ImageFolders);
    choose_->setText(session_.source == S::ImageFolders ? tr("&Choose a folder…") : tr("&Choose a video…"));
    const bool stored = session_.hasClip(gesture_);
    store_->setText(isLive ? (stored ? tr("Record &again") : tr("&Record"))
                           : (stored ? tr("&Replace the stored clip") : tr("&Store this clip")));
    if (session_.source == S::LongVideo && scrubber_->path() != q(session_.longVideo) && !session_.longVideo.empty()) {
        try {
            const FrameRange keep = scrubber_->isOpen() ? scrubber_->range() : FrameRange{};
            scrubber_->open(q(session_.longVideo));
            if (keep.length() > 0)
                scrubber_->setRange(keep);
        } catch (const Error& e) {
            showError(q(e.what()));
        }
    }
    store_->setEnabled(isLive || scrubber_->isOpen());
    status_->setText(status());
    updatePicture();
}

void ClipCapture::updatePicture()
{
    if (live() && isVisible() && !recording_)
        framing_->start(session_.liveSpec, session_.markers ? "markers" : "landmarks");
    else
        framing_->stop();
}

void ClipCapture::showEvent(QShowEvent* event)
{
    QWidget::showEvent(event);
    updatePicture();
}

void ClipCapture::hideEvent(QHideEvent* event)
{
    framing_->stop(); // the next page's picture, or the Source page's, takes the camera
    QWidget::hideEvent(event);
}

QString ClipCapture::status() const
{
    const auto clips = session_.clips();
    const auto it = clips.find(gesture_);
    if (it == clips.end())
        return tr("No clip of the %1 is stored yet.").arg(spoken(gesture_));
    const db::Clip c = session_.document().project().clips().get(it->second);
    return tr("Stored: %1 frames at %2 fps (%3). Do it again to replace it.")
        .arg(c.video.frameCount)
        .arg(c.video.fps, 0, 'f', 0)
        .arg(q(c.sourceFile));
}

void ClipCapture::choose()
{
    const bool folder = session_.source == WizardSession::Source::ImageFolders;
    const QString title = tr("The %1").arg(spoken(gesture_));
    const QString path = folder ? prompts_.chooseFolder(title)
                                : prompts_.openFile(title, tr("Videos (*.mp4 *.mkv *.avi *.mov *.webm);;All files (*)"));
    if (path.isEmpty())
        return;
    try {
        scrubber_->open(path);
    } catch (const Error& e) {
        showError(q(e.what()));
        return;
    }
    refresh();
}

bool ClipCapture::succeeded(const ProgressTask::Result& r)
{
    if (r.outcome == ProgressTask::Outcome::Failed)
        showError(r.error);
    return r.outcome == ProgressTask::Outcome::Done;
}

void ClipCapture::showError(const QString& text)
{
    check_label_->setText(QString("<span style='color:#b00'>%1</span>").arg(text.toHtmlEscaped()));
    prompts_.showError(tr("The %1").arg(spoken(gesture_)), text);
}

bool ClipCapture::store()
{
    namespace fs = std::filesystem;
    const fs::path out = session_.workFile(gesture_ + ".mkv");
    std::error_code ec;
    fs::remove(out, ec);
    fs::path file;
    if (live()) {
        const std::string spec = session_.liveSpec;
        const double seconds = seconds_->value();
        std::mutex mutex;
        cv::Mat latest;
        // The camera is one device: the live picture lets go of it, and the recording's frames show instead.
        recording_ = true;
        updatePicture();
        ProgressTask task(this, tr("Get ready for the %1…").arg(spoken(gesture_)));
        connect(&task, &ProgressTask::progressed, this, [&](qint64 done, qint64 total, QProgressDialog* dialog) {
            std::lock_guard lock(mutex);
            framing_->showFrame(latest);
            if (total > 0)
                dialog->setLabelText(tr("Recording the %1: %2 of %3 frames").arg(spoken(gesture_)).arg(done).arg(total));
        });
        const ProgressTask::Result r = task.run([&](const StepProgress& progress) {
            const std::unique_ptr<LiveSource> source = openLiveSource(spec);
            const double fps = source->fps() > 0 ? source->fps() : 30;
            const int frames = static_cast<int>(seconds * fps + 0.5);
            // The countdown: three seconds of the live picture before recording starts.
            const auto start = std::chrono::steady_clock::now();
            cv::Mat frame;
            while (std::chrono::steady_clock::now() - start < std::chrono::seconds(3) && source->read(frame)) {
                {
                    std::lock_guard lock(mutex);
                    latest = frame.clone();
                }
                if (!progress(0, 0))
                    throw StepCancelled("recording");
            }
            bool stop = false;
            writeClip(*source, std::nullopt, out, fps, [&](const cv::Mat& f, int written) {
                {
                    std::lock_guard lock(mutex);
                    latest = f.clone();
                }
                stop = !progress(written, frames);
                return !stop && written < frames;
            });
            if (stop)
                throw StepCancelled("recording");
        });
        recording_ = false;
        if (!succeeded(r)) {
            updatePicture();
            return false;
        }
        file = out;
    } else {
        if (!scrubber_->isOpen())
            return false;
        const QString path = scrubber_->path();
        const FrameRange range = scrubber_->range();
        const bool whole = range.first == 0 && range.last == scrubber_->frameCount() - 1;
        if (session_.source == WizardSession::Source::Videos && whole && QFileInfo(path).isFile()) {
            file = path.toStdString(); // the video as it is
        } else {
            ProgressTask task(this, tr("Storing the %1…").arg(spoken(gesture_)));
            const ProgressTask::Result r = task.run([&](const StepProgress& progress) {
                const std::unique_ptr<FrameSource> source = openFrameSource(path.toStdString());
                writeClip(*source, range, out, 30, [&](const cv::Mat&, int written) {
                    reportStep(progress, written, range.length(), "storing the clip");
                    return true;
                });
            });
            if (!succeeded(r))
                return false;
            file = out;
        }
    }
    try {
        session_.storeClip(gesture_, file);
    } catch (const std::exception& e) {
        showError(q(e.what()));
        updatePicture();
        return false;
    }
    fs::remove(out, ec);
    refresh();
    runCheck();
    emit stored(q(gesture_));
    return true;
}

void ClipCapture::runCheck()
{
    check_.reset();
    if (gesture_ != "neutral" && !session_.hasClip("neutral")) {
        check_label_->setText(tr("Stored. It is checked once the neutral face is recorded."));
        return;
    }
    SessionManifest manifest;
    try {
        manifest = gesture_ == "neutral" ? session_.exportSession({"neutral"}) : session_.exportSession({"neutral", gesture_});
    } catch (const std::exception& e) {
        showError(q(e.what()));
        return;
    }
    std::optional<GestureCheckResult> result;
    ProgressTask task(this, tr("Checking the %1…").arg(spoken(gesture_)));
    const ProgressTask::Result r = task.run([&](const StepProgress& progress) {
        result = session_.checkClip(manifest, gesture_, [&](double f, const std::string&) {
            return progress(static_cast<long long>(f * 1000), 1000);
        });
    });
    if (r.outcome != ProgressTask::Outcome::Done || !result) {
        check_label_->setText(r.outcome == ProgressTask::Outcome::Failed
                                  ? QString("<span style='color:#b00'>%1</span>").arg(r.error.toHtmlEscaped())
                                  : tr("Not checked (cancelled)."));
        return;
    }
    check_ = result;
    if (result->ok())
        check_label_->setText(QString("<span style='color:#070'>✔ %1</span>")
                                  .arg(tr("Face found in %1 of %2 frames%3.")
                                           .arg(result->found)
                                           .arg(result->frames)
                                           .arg(gesture_ == "neutral" ? QString() : tr("; the expected regions moved"))));
    else
        check_label_->setText(QString("<span style='color:#b60'>⚠ %1</span>").arg(q(result->warning).toHtmlEscaped()));
}

} // namespace coart::ui
