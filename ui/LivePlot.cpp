#include "ui/LivePlot.h"

#include <QChart>
#include <QLegend>
#include <QLegendMarker>
#include <QLineSeries>
#include <QPen>
#include <QValueAxis>

namespace coart::ui {

LivePlot::LivePlot(QWidget* parent) : QChartView(parent)
{
    auto* chart = new QChart;
    chart->legend()->setAlignment(Qt::AlignRight);
    chart->setMargins({2, 2, 2, 2});
    x_ = new QValueAxis;
    x_->setTitleText(tr("seconds"));
    y_ = new QValueAxis;
    y_->setRange(0, 1);
    y_->setTickCount(3);
    chart->addAxis(x_, Qt::AlignBottom);
    chart->addAxis(y_, Qt::AlignLeft);
    setChart(chart);
    setRenderHint(QPainter::Antialiasing);
    setMinimumHeight(160);
}

void LivePlot::setMuscles(const std::vector<std::string>& names)
{
    chart()->removeAllSeries();
    series_.clear();
    marker_ = nullptr;
    for (const std::string& name : names) {
        auto* s = new QLineSeries;
        s->setName(QString::fromStdString(name));
        chart()->addSeries(s);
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
        for (const CurveFrame& f : frames)
            if (m < f.analysis.levels.size())
                points.append({f.time, f.analysis.levels[m]});
        series_[m]->replace(points); // one repaint, not one per point
    }
    x_->setRange(0, frames.empty() ? window_ : std::max(frames.back().time, 1e-3));
}

void LivePlot::setMarker(double seconds)
{
    if (!marker_) {
        marker_ = new QLineSeries;
        marker_->setPen(QPen(QColor(200, 40, 40), 1.5));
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
    const QList<QLegendMarker*> markers = chart()->legend()->markers(series_[static_cast<std::size_t>(muscle)]);
    for (QLegendMarker* marker : markers) {
        marker->setVisible(true);
        QFont f = marker->font();
        f.setStrikeOut(!visible);
        marker->setFont(f);
    }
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
