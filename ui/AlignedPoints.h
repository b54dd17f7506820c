#pragma once
// The aligner's points over an input frame, drawn the same way wherever a live picture is shown (the live
// preview, the training wizard's framing view): green when this frame measured the face, amber when the points
// are tracked or held from an earlier frame.
#include <opencv2/core.hpp>

#include <QColor>
#include <QPainter>

#include <vector>

namespace coart::ui {

inline QColor alignmentColour(bool found) { return found ? QColor(40, 220, 90) : QColor(230, 160, 30); }

/// Dots of `radius` image pixels; leaves the painter with no pen and the colour as its brush.
inline void drawAlignedPoints(QPainter& p, const std::vector<cv::Point2f>& points, bool found, double radius)
{
    p.setRenderHint(QPainter::Antialiasing);
    p.setPen(Qt::NoPen);
    p.setBrush(alignmentColour(found));
    for (const cv::Point2f& pt : points)
        p.drawEllipse(QPointF(pt.x, pt.y), radius, radius);
}

} // namespace coart::ui
