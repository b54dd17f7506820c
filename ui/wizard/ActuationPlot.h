#pragma once
// ActuationPlot — the training report's picture of each gesture's actuation under the trained model: one lane per
// gesture clip, its curve over the clip's frames in [0, 1], the bounded range used shaded (core/train
// GestureCheck.h actuationCurve).
#include "core/model/FrameRange.h"

#include <QString>
#include <QWidget>

#include <optional>
#include <vector>

namespace coart::ui {

class ActuationPlot : public QWidget {
    Q_OBJECT
public:
    struct Lane {
        QString name;
        std::vector<double> curve;
        std::optional<FrameRange> range;
        bool weak = false;
    };
    explicit ActuationPlot(QWidget* parent = nullptr);
    void setLanes(std::vector<Lane> lanes);
    const std::vector<Lane>& lanes() const { return lanes_; }
    QSize sizeHint() const override;

protected:
    void paintEvent(QPaintEvent*) override;

private:
    std::vector<Lane> lanes_;
};

} // namespace coart::ui
