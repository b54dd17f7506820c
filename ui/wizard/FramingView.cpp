#include "ui/wizard/FramingView.h"

#include "ui/AlignedPoints.h"
#include "ui/ImageConvert.h"

#include <QHBoxLayout>
#include <QLabel>
#include <QPainter>
#include <QVBoxLayout>

#include <opencv2/imgproc.hpp>

namespace coart::ui {

namespace {

QString q(const std::string& s) { return QString::fromStdString(s); }

// The frame with the aligner's points and the box around them.
QImage annotated(const FramingFrame& f)
{
    QImage image = toQImage(f.input).convertToFormat(QImage::Format_RGB32);
    if (f.face.points.empty())
        return image;
    QPainter p(&image);
    const double dot = std::max(1.5, image.height() / 240.0);
    drawAlignedPoints(p, f.face.points, f.face.found, dot);
    const QColor colour = alignmentColour(f.face.found);
    const cv::Rect box = cv::boundingRect(f.face.points);
    p.setBrush(Qt::NoBrush);
    p.setPen(QPen(colour, dot * 0.8));
    p.drawRect(QRectF(box.x, box.y, box.width, box.height).adjusted(-8, -8, 8, 8));
    return image;
}

} // namespace

FramingView::FramingView(QWidget* parent) : QWidget(parent)
{
    picture_ = new QLabel(tr("The live picture shows here."));
    picture_->setObjectName("framingPicture");
    picture_->setAlignment(Qt::AlignCenter);
    picture_->setMinimumSize(240, 180);
    picture_->setFrameShape(QFrame::StyledPanel);
    picture_->setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Expanding);
    badge_ = new QLabel;
    badge_->setObjectName("faceFound");
    hints_ = new QLabel;
    hints_->setObjectName("liveHints");
    hints_->setWordWrap(true);
    auto* status = new QHBoxLayout;
    status->addWidget(badge_);
    status->addWidget(hints_, 1);
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->addWidget(picture_, 1);
    layout->addLayout(status);
}

FramingView::~FramingView() { stop(); }

bool FramingView::running() const { return monitor_ && monitor_->running(); }

void FramingView::start(const std::string& spec, const std::string& aligner)
{
    if (running() && spec == spec_ && aligner == aligner_)
        return;
    stop();
    spec_ = spec;
    aligner_ = aligner;
    monitor_ = std::make_unique<FramingMonitor>(aligner);
    const int generation = ++generation_;
    badge_->setText(QString("<span style='color:#666'>● %1</span>").arg(tr("Starting…")));
    hints_->setText(tr("Opening %1").arg(q(spec).toHtmlEscaped()));
    monitor_->start(
        spec,
        [this, generation](FramingFrame&& f) {
            {
                std::lock_guard lock(pendingMutex_);
                pending_ = std::move(f);
                pendingGeneration_ = generation;
            }
            // One queued call at a time: a GUI that falls behind shows the newest picture when it comes.
            if (!posted_.exchange(true))
                QMetaObject::invokeMethod(this, &FramingView::drain, Qt::QueuedConnection);
        },
        [this, generation](const std::string& error) {
            QMetaObject::invokeMethod(
                this,
                [this, generation, e = q(error)] {
                    if (generation != generation_)
                        return; // the end of an earlier run
                    drain(); // the last picture first
                    if (!e.isEmpty()) {
                        badge_->setText(QString("<span style='color:#b00'>● %1</span>").arg(tr("No picture")));
                        hints_->setText(QString("<span style='color:#b00'>%1</span>").arg(e.toHtmlEscaped()));
                    }
                    emit ended(e);
                },
                Qt::QueuedConnection);
        });
}

void FramingView::stop()
{
    if (monitor_)
        monitor_->stop();
    // A result queued before the stop is still shown by drain(); none comes after it.
}

void FramingView::drain()
{
    posted_ = false;
    std::optional<FramingFrame> f;
    {
        std::lock_guard lock(pendingMutex_);
        f.swap(pending_);
        if (pendingGeneration_ != generation_)
            f.reset();
    }
    if (!f)
        return;
    picture_->setPixmap(QPixmap::fromImage(annotated(*f)).scaled(picture_->size() - QSize(4, 4), Qt::KeepAspectRatio,
                                                                 Qt::SmoothTransformation));
    showVerdict(*f);
    ++shown_;
    emit framed(faceFound_);
}

void FramingView::showVerdict(const FramingFrame& f)
{
    faceFound_ = !f.face.lost;
    const bool good = faceFound_ && f.hints.empty();
    badge_->setText(faceFound_ ? QString("<span style='color:%1'>● %2</span>").arg(good ? "#070" : "#b60", tr("Face found"))
                               : QString("<span style='color:#b00'>● %1</span>").arg(tr("No face")));
    QStringList lines;
    for (const auto& h : f.hints)
        lines << q(h).toHtmlEscaped();
    const QString rate = tr("%1 frames a second").arg(f.fps, 0, 'f', 0);
    hints_->setText(good ? QString("<span style='color:#070'>%1</span> <span style='color:#666'>(%2)</span>")
                               .arg(tr("Ready to record."), rate)
                         : QString("<span style='color:#b60'>%1</span> <span style='color:#666'>(%2)</span>")
                               .arg(lines.join("; "), rate));
}

void FramingView::showFrame(const cv::Mat& frame)
{
    if (frame.empty())
        return;
    picture_->setPixmap(QPixmap::fromImage(toQImage(frame)).scaled(picture_->size() - QSize(4, 4), Qt::KeepAspectRatio,
                                                                   Qt::SmoothTransformation));
}

QString FramingView::statusText() const { return badge_->text() + " " + hints_->text(); }

} // namespace coart::ui
