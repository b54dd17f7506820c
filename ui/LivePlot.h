#pragma once
// LivePlot — the live preview's scrolling plot (Qt Charts, after its `dynamicspline` example): one line per muscle
// over the last seconds, levels 0..1; clicking a muscle in the legend hides or shows its line. The take player
// shows a whole take in it at once, with a marker at the frame shown.
#include "core/analyze/Curves.h"

#include <QChartView>

#include <string>
#include <vector>

class QLineSeries;
class QValueAxis;

namespace coart::ui {

class LivePlot : public QChartView {
    Q_OBJECT
public:
    explicit LivePlot(QWidget* parent = nullptr);

    /// One line per muscle, named; clears the plot.
    void setMuscles(const std::vector<std::string>& names);
    /// Adds a frame at its time; the x axis follows the newest `window` seconds, older points are dropped.
    void append(const CurveFrame& frame);
    void clear();
    /// A whole recording at once (a take): every frame's levels, the x axis spanning its duration.
    void setCurves(const std::vector<CurveFrame>& frames);
    /// A vertical line at `seconds` (the frame a take player shows); outside the legend.
    void setMarker(double seconds);
    void setWindow(double seconds) { window_ = seconds; }
    void setMuscleVisible(int muscle, bool visible);
    bool isMuscleVisible(int muscle) const;
    /// The points of a muscle's line (within the window).
    QList<QPointF> points(int muscle) const;

private:
    std::vector<QLineSeries*> series_;
    QLineSeries* marker_ = nullptr;
    QValueAxis* x_ = nullptr;
    QValueAxis* y_ = nullptr;
    double window_ = 10;
};

} // namespace coart::ui
