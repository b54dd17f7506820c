#include "ui/wizard/ActuationPlot.h"

#include <QPainter>
#include <QPainterPath>

#include <algorithm>

namespace coart::ui {

namespace {
constexpr int kLane = 34, kLabel = 130;
}

ActuationPlot::ActuationPlot(QWidget* parent) : QWidget(parent) {}

void ActuationPlot::setLanes(std::vector<Lane> lanes)
{
    lanes_ = std::move(lanes);
    updateGeometry();
    setMinimumHeight(static_cast<int>(lanes_.size()) * kLane + 4);
    update();
}

QSize ActuationPlot::sizeHint() const { return {560, static_cast<int>(lanes_.size()) * kLane + 4}; }

void ActuationPlot::paintEvent(QPaintEvent*)
{
    QPainter p(this);
    p.setRenderHint(QPainter::Antialiasing);
    p.fillRect(rect(), palette().base());
    for (std::size_t i = 0; i < lanes_.size(); ++i) {
        const Lane& lane = lanes_[i];
        const QRectF r(kLabel, 2 + double(i) * kLane, width() - kLabel - 6, kLane - 6);
        p.setPen(lane.weak ? QColor(190, 90, 0) : palette().text().color());
        p.drawText(QRectF(4, r.top(), kLabel - 8, r.height()), Qt::AlignVCenter | Qt::AlignRight,
                   lane.weak ? lane.name + " ⚠" : lane.name);
        p.setPen(QPen(palette().mid().color(), 1));
        p.drawRect(r);
        const int n = static_cast<int>(lane.curve.size());
        if (n == 0)
            continue;
        const auto x = [&](double f) { return r.left() + (f + 0.5) * r.width() / n; };
        if (lane.range)
            p.fillRect(QRectF(x(lane.range->first - 0.5), r.top(), x(lane.range->last + 0.5) - x(lane.range->first - 0.5),
                              r.height()),
                       QColor(80, 160, 255, 50));
        QPainterPath path;
        for (int f = 0; f < n; ++f) {
            const QPointF pt(x(f), r.bottom() - std::clamp(lane.curve[std::size_t(f)], 0.0, 1.0) * r.height());
            if (f == 0)
                path.moveTo(pt);
            else
                path.lineTo(pt);
        }
        p.setPen(QPen(lane.weak ? QColor(200, 100, 0) : QColor(20, 120, 60), 1.6));
        p.drawPath(path);
    }
}

} // namespace coart::ui
