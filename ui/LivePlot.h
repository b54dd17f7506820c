#pragma once
// LivePlot — the live preview's scrolling plot (Qt Charts, after its `dynamicspline` example): one line per muscle
// over the last seconds, levels 0..1; clicking a muscle in the legend hides or shows its line. The take player
// shows a whole take in it at once, with a marker at the frame shown.
// Every muscle has a line of its own look (Qt's theme repeats five colours, so 19 muscles were unreadable): a
// colour per muscle group, the two sides of a "-left"/"-right" pair in that colour, the right side darker and
// dashed.
#include "core/analyze/Curves.h"

#include <QChartView>
#include <QPen>
#include <QPixmap>

#include <string>
#include <vector>

class QLineSeries;
class QValueAxis;

namespace coart::ui {

class LivePlot : public QChartView {
    Q_OBJECT
public:
    explicit LivePlot(QWidget* parent = nullptr);

    /// The level a muscle must reach somewhere in a take (setCurves) to be plotted and listed.
    static constexpr double kActsInTake = 0.05;

    /// One line per muscle, named; clears the plot.
    void setMuscles(const std::vector<std::string>& names);
    /// Adds a frame at its time; the x axis follows the newest `window` seconds, older points are dropped.
    void append(const CurveFrame& frame);
    void clear();
    /// A whole recording at once (a take): every frame's levels, the x axis spanning its duration. A muscle that
    /// never reaches kActsInTake in it is hidden, its line and its legend entry.
    void setCurves(const std::vector<CurveFrame>& frames);
    /// A vertical line at `seconds` (the frame a take player shows); outside the legend.
    void setMarker(double seconds);
    void setWindow(double seconds) { window_ = seconds; }
    void setMuscleVisible(int muscle, bool visible);
    bool isMuscleVisible(int muscle) const;
    /// Whether `muscle` has an entry in the legend (struck out when its line is hidden; none when a take never
    /// moves it).
    bool isMuscleListed(int muscle) const;
    /// The pen of a muscle's line (its colour and dash), for a key drawn elsewhere (the preview's meters).
    QPen pen(int muscle) const;
    /// A small picture of that pen, for a check box or a list: the key of a line.
    QPixmap key(int muscle) const;
    /// The chart's own legend (the preview's meters are its key instead).
    void setLegendVisible(bool visible);
    /// The points of a muscle's line (within the window).
    QList<QPointF> points(int muscle) const;

signals:
    /// A line was hidden or shown (from its legend entry or setMuscleVisible).
    void muscleVisibilityChanged(int muscle, bool visible);

private:
    std::vector<QLineSeries*> series_;
    std::vector<bool> listed_; ///< per muscle: has a legend entry (setCurves leaves out a take's quiet ones)
    QLineSeries* marker_ = nullptr;
    QValueAxis* x_ = nullptr;
    QValueAxis* y_ = nullptr;
    double window_ = 10;
};

} // namespace coart::ui
