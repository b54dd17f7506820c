#include "ui/wizard/RangeTimeline.h"

#include <QMouseEvent>
#include <QPainter>
#include <QPainterPath>

#include <algorithm>
#include <cmath>

namespace coart::ui {

namespace {
constexpr int kThumb = 64; // width of each of the two thumbnails at the left
constexpr double kGrab = 8; // pixels either side of a handle that pick it up
} // namespace

RangeTimeline::RangeTimeline(QWidget* parent) : QWidget(parent)
{
    setMinimumHeight(90);
    setMouseTracking(false);
}

void RangeTimeline::setClip(const std::vector<double>& curve, const std::vector<QImage>& frames)
{
    curve_ = curve;
    frames_ = frames;
    range_ = {0, std::max(0, frameCount() - 1)};
    update();
}

void RangeTimeline::setRange(const FrameRange& range)
{
    const int last = std::max(0, frameCount() - 1);
    const int first = std::clamp(range.first, 0, last);
    range_ = {first, std::clamp(range.last, first, last)};
    update();
}

void RangeTimeline::setWholeClip(bool whole)
{
    whole_ = whole;
    if (whole)
        range_ = {0, std::max(0, frameCount() - 1)};
    drag_ = Drag::None;
    update();
}

QRectF RangeTimeline::plotRect() const { return QRectF(2 * kThumb + 12, 4, width() - 2 * kThumb - 16, height() - 8); }

double RangeTimeline::xOfFrame(int f) const
{
    const QRectF r = plotRect();
    const int n = std::max(1, frameCount());
    return r.left() + (f + 0.5) * r.width() / n;
}

int RangeTimeline::frameAt(double x) const
{
    const QRectF r = plotRect();
    const int n = std::max(1, frameCount());
    return std::clamp(static_cast<int>(std::floor((x - r.left()) * n / r.width())), 0, n - 1);
}

void RangeTimeline::paintEvent(QPaintEvent*)
{
    QPainter p(this);
    p.setRenderHint(QPainter::Antialiasing);
    p.fillRect(rect(), palette().base());
    const QRectF r = plotRect();
    // Thumbnails of the onset and the peak (of the first and last frames of a clip used whole).
    for (int k = 0; k < 2; ++k) {
        const int f = k == 0 ? range_.first : range_.last;
        const QRectF box(4 + k * (kThumb + 4), 4, kThumb, height() - 20);
        if (f >= 0 && f < static_cast<int>(frames_.size()) && !frames_[std::size_t(f)].isNull())
            p.drawImage(box, frames_[std::size_t(f)].scaled(box.size().toSize(), Qt::KeepAspectRatio));
        p.setPen(palette().text().color());
        p.drawText(QRectF(box.left(), height() - 16, kThumb, 14), Qt::AlignCenter,
                   whole_ ? (k == 0 ? tr("first %1") : tr("last %1")).arg(f)
                          : (k == 0 ? tr("onset %1") : tr("peak %1")).arg(f));
    }
    p.fillRect(QRectF(xOfFrame(range_.first) - r.width() / std::max(1, frameCount()) / 2, r.top(),
                      xOfFrame(range_.last) - xOfFrame(range_.first) + r.width() / std::max(1, frameCount()), r.height()),
               QColor(80, 160, 255, 60));
    p.setPen(QPen(palette().mid().color(), 1));
    p.drawRect(r);
    if (curve_.empty())
        return;
    QPainterPath path;
    for (int f = 0; f < frameCount(); ++f) {
        const QPointF pt(xOfFrame(f), r.bottom() - std::clamp(curve_[std::size_t(f)], 0.0, 1.0) * r.height());
        if (f == 0)
            path.moveTo(pt);
        else
            path.lineTo(pt);
    }
    p.setPen(QPen(QColor(30, 90, 200), 1.6));
    p.drawPath(path);
    for (int f : {range_.first, range_.last}) {
        if (whole_)
            break; // nothing to drag
        p.setPen(QPen(QColor(220, 80, 0), 2));
        p.drawLine(QPointF(xOfFrame(f), r.top()), QPointF(xOfFrame(f), r.bottom()));
    }
}

void RangeTimeline::mousePressEvent(QMouseEvent* e)
{
    const double x = e->position().x();
    const double toFirst = std::abs(x - xOfFrame(range_.first)), toLast = std::abs(x - xOfFrame(range_.last));
    if (whole_ || std::min(toFirst, toLast) > kGrab) {
        drag_ = Drag::None;
        return;
    }
    drag_ = toFirst < toLast || (toFirst == toLast && x < xOfFrame(range_.first)) ? Drag::First : Drag::Last;
}

void RangeTimeline::mouseMoveEvent(QMouseEvent* e)
{
    if (drag_ == Drag::None)
        return;
    const int f = frameAt(e->position().x());
    if (drag_ == Drag::First)
        range_.first = std::min(f, range_.last);
    else
        range_.last = std::max(f, range_.first);
    update();
}

void RangeTimeline::mouseReleaseEvent(QMouseEvent* e)
{
    if (drag_ == Drag::None)
        return;
    mouseMoveEvent(e);
    drag_ = Drag::None;
    emit rangeEdited(range_);
}

} // namespace coart::ui
