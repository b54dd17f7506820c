#pragma once
// RangeTimeline — one clip's bounded gesture (paper §5: onset → peak) on a timeline for the training wizard's
// review: the clip's motion curve, the range shaded, thumbnails of the onset and peak frames, and both ends
// draggable with the mouse. A drag ends in rangeEdited(); the wizard stores it as the clip's manual range. A clip
// used whole (the speech clip: every frame counts) shows its first and last frames, and nothing to drag.
#include "core/model/FrameRange.h"

#include <QImage>
#include <QWidget>

#include <vector>

namespace coart::ui {

class RangeTimeline : public QWidget {
    Q_OBJECT
public:
    explicit RangeTimeline(QWidget* parent = nullptr);

    /// `curve`: per frame, 0..1. `frames`: per frame a small picture (may be empty).
    void setClip(const std::vector<double>& curve, const std::vector<QImage>& frames);
    void setRange(const FrameRange& range);
    /// The whole clip is used: the range is every frame, the thumbnails say "first" and "last", no handle drags.
    void setWholeClip(bool whole);
    bool isWholeClip() const { return whole_; }
    FrameRange range() const { return range_; }
    int frameCount() const { return static_cast<int>(curve_.size()); }

    /// The x of frame `f` in the widget (the middle of its column), and back.
    double xOfFrame(int f) const;
    int frameAt(double x) const;

    QSize sizeHint() const override { return {560, 96}; }

signals:
    void rangeEdited(coart::FrameRange range);

protected:
    void paintEvent(QPaintEvent*) override;
    void mousePressEvent(QMouseEvent* e) override;
    void mouseMoveEvent(QMouseEvent* e) override;
    void mouseReleaseEvent(QMouseEvent* e) override;

private:
    QRectF plotRect() const;

    std::vector<double> curve_;
    std::vector<QImage> frames_;
    FrameRange range_;
    enum class Drag { None, First, Last } drag_ = Drag::None;
    bool whole_ = false;
};

} // namespace coart::ui
