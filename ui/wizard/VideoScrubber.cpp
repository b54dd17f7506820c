#include "ui/wizard/VideoScrubber.h"

#include "core/Error.h"
#include "ui/ImageConvert.h"

#include <QGridLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QPushButton>
#include <QSlider>
#include <QVBoxLayout>

#include <algorithm>

namespace coart::ui {

namespace {

QLabel* thumbLabel(const QString& name)
{
    auto* l = new QLabel;
    l->setObjectName(name);
    l->setFixedSize(96, 72);
    l->setAlignment(Qt::AlignCenter);
    l->setFrameShape(QFrame::StyledPanel);
    return l;
}

} // namespace

VideoScrubber::VideoScrubber(QWidget* parent) : QWidget(parent)
{
    view_ = new QLabel(tr("No video"));
    view_->setObjectName("scrubberFrame");
    view_->setAlignment(Qt::AlignCenter);
    view_->setMinimumSize(320, 200);
    view_->setFrameShape(QFrame::StyledPanel);
    slider_ = new QSlider(Qt::Horizontal);
    slider_->setObjectName("scrubberSlider");
    slider_->setEnabled(false);
    position_ = new QLabel;
    markIn_ = new QPushButton(tr("Mark &in"));
    markIn_->setObjectName("markIn");
    markOut_ = new QPushButton(tr("Mark &out"));
    markOut_->setObjectName("markOut");
    inThumb_ = thumbLabel("inThumbnail");
    outThumb_ = thumbLabel("outThumbnail");
    marks_ = new QLabel;
    marks_->setObjectName("marks");

    auto* sliderRow = new QHBoxLayout;
    sliderRow->addWidget(slider_, 1);
    sliderRow->addWidget(position_);
    auto* markRow = new QGridLayout;
    markRow->addWidget(markIn_, 0, 0);
    markRow->addWidget(inThumb_, 1, 0);
    markRow->addWidget(marks_, 0, 1, 2, 1, Qt::AlignCenter);
    markRow->addWidget(markOut_, 0, 2);
    markRow->addWidget(outThumb_, 1, 2);
    markRow->setColumnStretch(1, 1);
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->addWidget(view_, 1);
    layout->addLayout(sliderRow);
    layout->addLayout(markRow);

    connect(slider_, &QSlider::valueChanged, this, &VideoScrubber::showFrame);
    connect(markIn_, &QPushButton::clicked, this, &VideoScrubber::markIn);
    connect(markOut_, &QPushButton::clicked, this, &VideoScrubber::markOut);
    close();
}

VideoScrubber::~VideoScrubber() = default;

void VideoScrubber::open(const QString& path)
{
    std::unique_ptr<FrameSource> source = openFrameSource(path.toStdString());
    if (!source->canSeek() || source->frameCount() <= 0)
        throw Error(path.toStdString() + ": cannot be scrubbed (its container does not say how many frames it has)");
    source_ = std::move(source);
    path_ = path;
    frames_ = source_->frameCount();
    range_ = {0, frames_ - 1};
    slider_->blockSignals(true);
    slider_->setRange(0, frames_ - 1);
    slider_->setValue(0);
    slider_->blockSignals(false);
    for (QWidget* w : {static_cast<QWidget*>(slider_), static_cast<QWidget*>(markIn_), static_cast<QWidget*>(markOut_)})
        w->setEnabled(true);
    showFrame(0);
    updateMarks();
}

void VideoScrubber::close()
{
    source_.reset();
    path_.clear();
    frames_ = 0;
    range_ = {};
    for (QWidget* w : {static_cast<QWidget*>(slider_), static_cast<QWidget*>(markIn_), static_cast<QWidget*>(markOut_)})
        w->setEnabled(false);
    view_->setText(tr("No video"));
    position_->clear();
    inThumb_->clear();
    outThumb_->clear();
    marks_->clear();
}

QImage VideoScrubber::frameImage(int index, int height)
{
    if (!source_)
        return {};
    cv::Mat frame;
    source_->seek(index);
    if (!source_->read(frame))
        return {};
    return toQImage(frame).scaledToHeight(height, Qt::SmoothTransformation);
}

void VideoScrubber::showFrame(int index)
{
    if (!source_)
        return;
    index = std::clamp(index, 0, frames_ - 1);
    if (slider_->value() != index) {
        slider_->setValue(index); // comes back here through valueChanged
        return;
    }
    try {
        view_->setPixmap(QPixmap::fromImage(frameImage(index, std::max(120, view_->height() - 4))));
    } catch (const Error& e) {
        view_->setText(QString::fromStdString(e.what()));
    }
    position_->setText(tr("frame %1 of %2").arg(index).arg(frames_));
}

int VideoScrubber::currentFrame() const { return slider_->value(); }

void VideoScrubber::markIn()
{
    setRange({currentFrame(), std::max(currentFrame(), range_.last)});
}

void VideoScrubber::markOut()
{
    setRange({std::min(range_.first, currentFrame()), currentFrame()});
}

void VideoScrubber::setRange(const FrameRange& range)
{
    if (!source_)
        return;
    const int first = std::clamp(range.first, 0, frames_ - 1);
    range_ = {first, std::clamp(range.last, first, frames_ - 1)};
    updateMarks();
    emit rangeChanged(range_);
}

void VideoScrubber::updateMarks()
{
    if (!source_)
        return;
    const int current = currentFrame();
    try {
        inThumb_->setPixmap(QPixmap::fromImage(frameImage(range_.first, inThumb_->height() - 4)));
        outThumb_->setPixmap(QPixmap::fromImage(frameImage(range_.last, outThumb_->height() - 4)));
    } catch (const Error&) {
        // the frame view says what is wrong with the video
    }
    marks_->setText(tr("in %1 · out %2 (%3 frames)").arg(range_.first).arg(range_.last).arg(range_.length()));
    source_->seek(current);
}

} // namespace coart::ui
