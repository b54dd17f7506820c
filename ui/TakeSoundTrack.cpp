#include "ui/TakeSoundTrack.h"

#include <QContextMenuEvent>
#include <QMenu>
#include <QMouseEvent>
#include <QPainter>

#include <algorithm>
#include <cmath>

namespace coart::ui {

namespace {

constexpr double kGrab = 4; // px either side of a boundary that pick it up

QColor shapeColour(MouthShape s)
{
    // Closed and rest pale, the open shapes warmer with their openness (core/lipsync/MouthShape's table).
    if (s == MouthShape::X)
        return QColor(235, 235, 235);
    const int warm = static_cast<int>(std::lround(140 * shapeOpenness(s)));
    return QColor(200 + warm / 3, 215 - warm / 2, 235 - warm);
}

} // namespace

TakeSoundTrack::TakeSoundTrack(QWidget* parent) : QWidget(parent)
{
    setObjectName("takeSoundTrack");
    setMinimumHeight(70);
    setMouseTracking(true);
}

void TakeSoundTrack::setTrack(const std::optional<AudioClip>& sound, const MouthCueTrack& cues, double from, double to)
{
    sound_ = sound;
    cues_ = cues;
    from_ = from;
    to_ = to > from ? to : from + 1;
    dragging_ = -1;
    peaksWidth_ = -1;
    update();
}

void TakeSoundTrack::setCues(const MouthCueTrack& cues)
{
    cues_ = cues;
    dragging_ = -1;
    update();
}

void TakeSoundTrack::setMarker(double seconds)
{
    marker_ = seconds;
    update();
}

void TakeSoundTrack::setMargins(int left, int right)
{
    if (left == left_ && right == right_)
        return;
    left_ = left;
    right_ = right;
    peaksWidth_ = -1;
    update();
}

QRectF TakeSoundTrack::waveRect() const
{
    // Margins from a plot not laid out yet (a hidden window) could leave no room: then the whole width.
    const bool fit = left_ >= 0 && right_ >= 0 && left_ + right_ < width() / 2;
    const int left = fit ? left_ : 0, right = fit ? right_ : 0;
    return QRectF(left, 2, std::max(1, width() - left - right), height() * 0.55 - 4);
}

QRectF TakeSoundTrack::cueRect() const
{
    const QRectF w = waveRect();
    return QRectF(w.left(), w.bottom() + 4, w.width(), height() - w.bottom() - 6);
}

double TakeSoundTrack::xOf(double seconds) const
{
    const QRectF r = waveRect();
    return r.left() + (seconds - from_) / (to_ - from_) * r.width();
}

double TakeSoundTrack::secondsAt(double x) const
{
    const QRectF r = waveRect();
    return from_ + (x - r.left()) / r.width() * (to_ - from_);
}

int TakeSoundTrack::cueAt(double x) const
{
    const double t = secondsAt(x);
    for (std::size_t i = 0; i < cues_.size(); ++i)
        if (t >= cues_[i].start && t < cues_[i].end)
            return static_cast<int>(i);
    return -1;
}

int TakeSoundTrack::boundaryAt(double x) const
{
    int best = -1;
    double nearest = kGrab;
    for (std::size_t i = 1; i < cues_.size(); ++i) {
        const double d = std::abs(xOf(cues_[i].start) - x);
        if (d <= nearest) {
            nearest = d;
            best = static_cast<int>(i);
        }
    }
    return best;
}

void TakeSoundTrack::rebuildPeaks()
{
    const QRectF r = waveRect();
    const int w = static_cast<int>(r.width());
    peaksWidth_ = width();
    peaks_.assign(static_cast<std::size_t>(std::max(0, w)), {0.0f, 0.0f});
    if (!sound_ || sound_->samples.empty())
        return;
    const AudioClip& a = *sound_;
    for (int x = 0; x < w; ++x) {
        const double t0 = from_ + (to_ - from_) * x / w, t1 = from_ + (to_ - from_) * (x + 1) / w;
        const auto i0 = static_cast<long long>(std::floor((t0 - a.start) * a.sampleRate));
        const auto i1 = static_cast<long long>(std::ceil((t1 - a.start) * a.sampleRate));
        const long long lo = std::max(0LL, i0), hi = std::min(static_cast<long long>(a.samples.size()), i1);
        if (lo >= hi)
            continue;
        const auto [mn, mx] = std::minmax_element(a.samples.begin() + lo, a.samples.begin() + hi);
        peaks_[static_cast<std::size_t>(x)] = {*mn, *mx};
    }
}

void TakeSoundTrack::paintEvent(QPaintEvent*)
{
    if (peaksWidth_ != width())
        rebuildPeaks();
    QPainter p(this);
    p.fillRect(rect(), palette().base());
    const QRectF wave = waveRect(), cue = cueRect();
    p.setPen(palette().mid().color());
    p.drawRect(wave);
    if (!sound_) {
        p.setPen(palette().placeholderText().color());
        p.drawText(wave, Qt::AlignCenter, tr("no sound"));
    } else {
        p.setPen(QColor(40, 90, 160));
        const double mid = wave.center().y(), half = wave.height() / 2;
        for (std::size_t x = 0; x < peaks_.size(); ++x) {
            const double px = wave.left() + static_cast<double>(x) + 0.5;
            p.drawLine(QPointF(px, mid - peaks_[x].second * half), QPointF(px, mid - peaks_[x].first * half));
        }
    }
    // The cues, with a drag shown where it would put the boundary.
    MouthCueTrack shown = cues_;
    if (dragging_ > 0 && dragging_ < static_cast<int>(shown.size())) {
        shown[static_cast<std::size_t>(dragging_) - 1].end = dragTo_;
        shown[static_cast<std::size_t>(dragging_)].start = dragTo_;
    }
    if (shown.empty()) {
        p.setPen(palette().placeholderText().color());
        p.drawText(cue, Qt::AlignCenter, tr("no mouth cues"));
    }
    for (const MouthCue& c : shown) {
        const QRectF box(QPointF(xOf(c.start), cue.top()), QPointF(xOf(c.end), cue.bottom()));
        p.fillRect(box, shapeColour(c.shape));
        p.setPen(palette().mid().color());
        p.drawRect(box);
        if (box.width() > 9) {
            p.setPen(palette().text().color());
            p.drawText(box, Qt::AlignCenter, QString(QChar(shapeLetter(c.shape))));
        }
    }
    if (marker_ >= from_ && marker_ <= to_) {
        p.setPen(QPen(QColor(200, 40, 40), 1.5));
        p.drawLine(QPointF(xOf(marker_), 0), QPointF(xOf(marker_), height()));
    }
}

void TakeSoundTrack::mousePressEvent(QMouseEvent* e)
{
    if (e->button() == Qt::LeftButton && cueRect().contains(e->position())) {
        dragging_ = boundaryAt(e->position().x());
        if (dragging_ > 0)
            dragTo_ = cues_[static_cast<std::size_t>(dragging_)].start;
    }
    QWidget::mousePressEvent(e);
}

void TakeSoundTrack::mouseMoveEvent(QMouseEvent* e)
{
    if (dragging_ > 0) {
        const MouthCue& before = cues_[static_cast<std::size_t>(dragging_) - 1];
        const MouthCue& after = cues_[static_cast<std::size_t>(dragging_)];
        dragTo_ = std::clamp(secondsAt(e->position().x()), before.start, after.end);
        update();
    } else {
        setCursor(cueRect().contains(e->position()) && boundaryAt(e->position().x()) > 0 ? Qt::SizeHorCursor
                                                                                         : Qt::ArrowCursor);
    }
    QWidget::mouseMoveEvent(e);
}

void TakeSoundTrack::mouseReleaseEvent(QMouseEvent* e)
{
    if (e->button() == Qt::LeftButton && dragging_ > 0) {
        const int cue = dragging_;
        const bool moved = dragTo_ != cues_[static_cast<std::size_t>(cue)].start;
        dragging_ = -1;
        update();
        if (moved)
            emit boundaryRequested(cue, dragTo_);
    }
    QWidget::mouseReleaseEvent(e);
}

void TakeSoundTrack::contextMenuEvent(QContextMenuEvent* e)
{
    const int cue = cueRect().contains(e->pos()) ? cueAt(e->pos().x()) : -1;
    if (cue < 0)
        return;
    QMenu menu(this);
    menu.setObjectName("cueShapeMenu");
    const MouthShape current = cues_[static_cast<std::size_t>(cue)].shape;
    for (const MouthShape s : kMouthShapes) {
        QAction* a = menu.addAction(tr("Shape %1").arg(QChar(shapeLetter(s))));
        a->setCheckable(true);
        a->setChecked(s == current);
        a->setData(static_cast<int>(s));
    }
    if (QAction* chosen = menu.exec(e->globalPos()); chosen && chosen->data().toInt() != static_cast<int>(current))
        emit shapeRequested(cue, static_cast<MouthShape>(chosen->data().toInt()));
}

} // namespace coart::ui
