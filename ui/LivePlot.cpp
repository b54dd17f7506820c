#include "ui/LivePlot.h"

#include <QChart>
#include <QLegend>
#include <QLegendMarker>
#include <QLineSeries>
#include <QPainter>
#include <QPen>
#include <QValueAxis>

#include <algorithm>
#include <cmath>

namespace coart::ui {

namespace {

/// The muscle group of a name: "zygomaticus-major-left" and "-right" are one group, the rest their own.
std::string groupOf(const std::string& name)
{
    for (const std::string side : {"-left", "-right"})
        if (name.ends_with(side))
            return name.substr(0, name.size() - side.size());
    return name;
}

/// One pen per muscle: a colour per group from Kelly's colours of maximum contrast (those that show on white, in
/// his order, which keeps neighbours apart), then hues stepping round the circle by the golden ratio.
std::vector<QPen> musclePens(const std::vector<std::string>& names)
{
    static const char* const kelly[] = {"#00538A", "#C10020", "#007D34", "#FF6800", "#803E75", "#93AA00",
                                        "#F6768E", "#53377A", "#FFB300", "#7F180D", "#817066", "#CEA262"};
    constexpr std::size_t kKelly = std::size(kelly);
    std::vector<std::string> groups;
    std::vector<QPen> pens;
    for (const std::string& name : names) {
        const std::string g = groupOf(name);
        auto it = std::find(groups.begin(), groups.end(), g);
        if (it == groups.end())
            it = groups.insert(groups.end(), g);
        const auto index = static_cast<std::size_t>(it - groups.begin());
        QColor colour = index < kKelly
                            ? QColor(kelly[index])
                            : QColor::fromHslF(static_cast<float>(std::fmod(0.618034 * double(index - kKelly), 1.0)),
                                               0.8f, 0.42f);
        const bool right = name.ends_with("-right");
        QPen pen(right ? colour.darker(140) : colour, 1.6);
        if (right)
            pen.setStyle(Qt::DashLine);
        pens.push_back(pen);
    }
    return pens;
}

} // namespace

// The chart is given to the constructor: setChart() on a view made without one releases the view's default chart
// without deleting it (Qt's documentation), which leaked a chart, its legend and items per plot (LeakSanitizer).
LivePlot::LivePlot(QWidget* parent) : QChartView(new QChart, parent)
{
    QChart* chart = this->chart();
    chart->legend()->setAlignment(Qt::AlignRight);
    QFont small = chart->legend()->font();
    small.setPointSizeF(small.pointSizeF() * 0.85); // 19 muscles' entries fit beside a take's plot
    chart->legend()->setFont(small);
    chart->setMargins({2, 2, 2, 2});
    x_ = new QValueAxis;
    x_->setTitleText(tr("seconds"));
    y_ = new QValueAxis;
    y_->setRange(0, 1);
    y_->setTickCount(3);
    chart->addAxis(x_, Qt::AlignBottom);
    chart->addAxis(y_, Qt::AlignLeft);
    setRenderHint(QPainter::Antialiasing);
    setMinimumHeight(160);
}

void LivePlot::setMuscles(const std::vector<std::string>& names)
{
    chart()->removeAllSeries();
    series_.clear();
    listed_.assign(names.size(), true);
    marker_ = nullptr;
    const std::vector<QPen> pens = musclePens(names);
    for (std::size_t m = 0; m < names.size(); ++m) {
        auto* s = new QLineSeries;
        s->setName(QString::fromStdString(names[m]));
        chart()->addSeries(s);
        s->setPen(pens[m]); // after addSeries, which gives it the theme's colour
        s->attachAxis(x_);
        s->attachAxis(y_);
        series_.push_back(s);
    }
    // A muscle's legend entry toggles its line; the entry stays, dimmed, so it can be turned back on.
    const QList<QLegendMarker*> markers = chart()->legend()->markers();
    for (int i = 0; i < markers.size(); ++i)
        connect(markers[i], &QLegendMarker::clicked, this, [this, i] { setMuscleVisible(i, !isMuscleVisible(i)); });
    x_->setRange(0, window_);
}

void LivePlot::setCurves(const std::vector<CurveFrame>& frames)
{
    for (std::size_t m = 0; m < series_.size(); ++m) {
        QList<QPointF> points;
        points.reserve(static_cast<qsizetype>(frames.size()));
        double peak = 0;
        for (const CurveFrame& f : frames)
            if (m < f.analysis.levels.size()) {
                points.append({f.time, f.analysis.levels[m]});
                peak = std::max(peak, f.analysis.levels[m]);
            }
        series_[m]->replace(points); // one repaint, not one per point
        // A muscle the whole take never moves is left out, line and legend entry: the legend lists those that act
        // (all 19 entries did not fit beside a take's plot, and the ones cut off could not be turned on).
        const bool acts = peak >= kActsInTake;
        listed_[m] = acts;
        series_[m]->setVisible(acts);
        for (QLegendMarker* marker : chart()->legend()->markers(series_[m]))
            marker->setVisible(acts);
    }
    x_->setRange(0, frames.empty() ? window_ : std::max(frames.back().time, 1e-3));
}

void LivePlot::setMarker(double seconds)
{
    if (!marker_) {
        marker_ = new QLineSeries;
        marker_->setPen(QPen(QColor(30, 30, 30), 1.2)); // black: no muscle's colour
        chart()->addSeries(marker_);
        marker_->attachAxis(x_);
        marker_->attachAxis(y_);
        for (QLegendMarker* m : chart()->legend()->markers(marker_))
            m->setVisible(false);
    }
    marker_->replace(QList<QPointF>{{seconds, 0.0}, {seconds, 1.0}});
}

void LivePlot::append(const CurveFrame& frame)
{
    const double t = frame.time;
    for (std::size_t m = 0; m < series_.size() && m < frame.analysis.levels.size(); ++m) {
        QLineSeries* s = series_[m];
        s->append(t, frame.analysis.levels[m]);
        int old = 0;
        while (old < s->count() && s->at(old).x() < t - window_)
            ++old;
        if (old > 1)
            s->removePoints(0, old - 1); // keep one point left of the window so the line reaches the edge
    }
    x_->setRange(std::max(0.0, t - window_), std::max(window_, t));
}

void LivePlot::clear()
{
    for (QLineSeries* s : series_)
        s->clear();
    if (marker_)
        marker_->clear();
    x_->setRange(0, window_);
}

void LivePlot::setMuscleVisible(int muscle, bool visible)
{
    if (muscle < 0 || muscle >= static_cast<int>(series_.size()))
        return;
    series_[static_cast<std::size_t>(muscle)]->setVisible(visible);
    listed_[static_cast<std::size_t>(muscle)] = true; // the entry shows, struck out or not
    const QList<QLegendMarker*> markers = chart()->legend()->markers(series_[static_cast<std::size_t>(muscle)]);
    for (QLegendMarker* marker : markers) {
        marker->setVisible(true);
        QFont f = marker->font();
        f.setStrikeOut(!visible);
        marker->setFont(f);
    }
    emit muscleVisibilityChanged(muscle, visible);
}

QPen LivePlot::pen(int muscle) const
{
    if (muscle < 0 || muscle >= static_cast<int>(series_.size()))
        return {};
    return series_[static_cast<std::size_t>(muscle)]->pen();
}

QPixmap LivePlot::key(int muscle) const
{
    QPixmap picture(22, 10);
    picture.fill(Qt::transparent);
    QPainter painter(&picture);
    painter.setRenderHint(QPainter::Antialiasing);
    QPen p = pen(muscle);
    p.setWidthF(2.2);
    painter.setPen(p);
    painter.drawLine(QPointF(1, 5), QPointF(21, 5));
    return picture;
}

void LivePlot::setLegendVisible(bool visible) { chart()->legend()->setVisible(visible); }

bool LivePlot::isMuscleListed(int muscle) const
{
    // Not QLegendMarker::isVisible(): that is its item's, which the legend's layout also hides when it does not fit.
    return muscle >= 0 && muscle < static_cast<int>(listed_.size()) && listed_[static_cast<std::size_t>(muscle)];
}

bool LivePlot::isMuscleVisible(int muscle) const
{
    return muscle >= 0 && muscle < static_cast<int>(series_.size()) && series_[static_cast<std::size_t>(muscle)]->isVisible();
}

QList<QPointF> LivePlot::points(int muscle) const
{
    if (muscle < 0 || muscle >= static_cast<int>(series_.size()))
        return {};
    return series_[static_cast<std::size_t>(muscle)]->points();
}

} // namespace coart::ui
