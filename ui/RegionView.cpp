#include "ui/RegionView.h"

#include "core/Error.h"
#include "core/render/CharacterEditing.h"
#include "core/render/FeatherMask.h"
#include "ui/ImageConvert.h"
#include "ui/ProjectDocument.h"
#include "ui/commands/CharacterCommands.h"
#include "ui/commands/MouthShapeCommand.h"

#include <QGraphicsPixmapItem>
#include <QGraphicsScene>
#include <QMouseEvent>
#include <QPainter>
#include <QPainterPath>
#include <QScrollBar>
#include <QWheelEvent>

#include <opencv2/imgproc.hpp>

#include <cmath>

namespace coart::ui {

namespace {

/// A colour per region (by its index in the character), the selected one opaque.
QColor regionColour(std::size_t i, int alpha)
{
    static const QColor palette[] = {{230, 80, 60}, {60, 160, 230}, {90, 200, 90}, {240, 180, 40}, {180, 90, 220},
                                     {40, 200, 190}, {240, 110, 170}, {150, 150, 60}, {110, 120, 240}};
    QColor c = palette[i % std::size(palette)];
    c.setAlpha(alpha);
    return c;
}

QPolygonF toPolygon(const std::vector<cv::Point>& points, cv::Point offset)
{
    QPolygonF p;
    for (const auto& pt : points)
        p << QPointF(pt.x + offset.x + 0.5, pt.y + offset.y + 0.5);
    return p;
}

QRectF toRect(const cv::Rect& r) { return QRectF(r.x, r.y, r.width, r.height); }

double distanceToSegment(QPointF p, QPointF a, QPointF b)
{
    const QPointF ab = b - a;
    const double len2 = QPointF::dotProduct(ab, ab);
    const double t = len2 > 0 ? std::clamp(QPointF::dotProduct(p - a, ab) / len2, 0.0, 1.0) : 0.0;
    const QPointF d = p - (a + t * ab);
    return std::hypot(d.x(), d.y());
}

} // namespace

RegionView::RegionView(ProjectDocument& document, QWidget* parent)
    : QGraphicsView(parent), document_(document), neutral_(new QGraphicsPixmapItem), feather_(new QGraphicsPixmapItem)
{
    setObjectName("regionView");
    setScene(new QGraphicsScene(this));
    scene()->addItem(neutral_);
    scene()->addItem(feather_);
    neutral_->setTransformationMode(Qt::SmoothTransformation);
    setBackgroundBrush(QColor(58, 58, 58));
    setTransformationAnchor(QGraphicsView::AnchorUnderMouse);
    setRenderHint(QPainter::Antialiasing);
    setMouseTracking(true);
    connect(&document_, &ProjectDocument::characterChanged, this, [this](long long id, const QString&) {
        if (id == character_)
            refresh();
    });
    connect(&document_, &ProjectDocument::reset, this, &RegionView::refresh);
}

void RegionView::setCharacter(long long id)
{
    character_ = id;
    selected_.clear();
    refresh();
    zoomToFit();
}

void RegionView::refresh()
{
    neutral_->setPixmap({});
    feather_->setPixmap({});
    canvas_ = {};
    if (character_ <= 0)
        return;
    try {
        const Character& c = document_.character(character_);
        canvas_ = c.canvas();
        neutral_->setPixmap(QPixmap::fromImage(toQImage(c.neutral)));
        scene()->setSceneRect(0, 0, canvas_.width, canvas_.height);
        bool found = false;
        for (const auto& r : c.regions)
            found |= QString::fromStdString(r.name) == selected_;
        if (!found)
            selected_.clear();
    } catch (const Error&) {
        character_ = 0;
    }
    refreshFeather();
    viewport()->update();
}

void RegionView::refreshFeather()
{
    feather_->setPixmap({});
    if (character_ <= 0 || selected_.isEmpty())
        return;
    const Character& c = document_.character(character_);
    const CharacterRegion& r = regionNamed(c, selected_.toStdString());
    const cv::Mat1f alpha = featherMask(r.mask, c.featherPixels);
    // The ramp tinted strongly, the full inside lightly: what the compositor blends (paper §6).
    cv::Mat tint(r.mask.size(), CV_8UC4, cv::Scalar(0, 160, 255, 0));
    for (int y = 0; y < tint.rows; ++y)
        for (int x = 0; x < tint.cols; ++x) {
            const float a = alpha(y, x);
            tint.at<cv::Vec4b>(y, x)[3] = a <= 0 ? 0 : a < 1 ? static_cast<uchar>(60 + 150 * (1 - a)) : 35;
        }
    feather_->setPixmap(QPixmap::fromImage(toQImage(tint)));
    feather_->setPos(r.placement.x, r.placement.y);
}

void RegionView::setTool(Tool tool)
{
    tool_ = tool;
    viewport()->setCursor(tool == Tool::Paint || tool == Tool::Erase ? Qt::CrossCursor : Qt::ArrowCursor);
    viewport()->update();
}

void RegionView::selectRegion(const QString& region)
{
    if (region == selected_)
        return;
    selected_ = region;
    refreshFeather();
    viewport()->update();
    emit regionSelected(region);
}

std::vector<cv::Point> RegionView::selectedOutline() const
{
    if (character_ <= 0 || selected_.isEmpty())
        return {};
    const CharacterRegion& r = regionNamed(document_.character(character_), selected_.toStdString());
    std::vector<cv::Point> out = maskOutline(r.mask);
    for (auto& p : out)
        p += r.placement.tl();
    return out;
}

void RegionView::zoomToFit()
{
    fitted_ = true;
    if (!canvas_.empty())
        fitInView(QRectF(0, 0, canvas_.width, canvas_.height), Qt::KeepAspectRatio);
}

void RegionView::resizeEvent(QResizeEvent* event)
{
    QGraphicsView::resizeEvent(event);
    if (fitted_)
        zoomToFit();
}

void RegionView::zoomBy(double factor)
{
    fitted_ = false;
    const double current = transform().m11();
    if (current * factor < 0.05 || current * factor > 40)
        return;
    scale(factor, factor);
}

double RegionView::tolerance() const { return 7.0 / std::max(1e-6, transform().m11()); }

QString RegionView::regionAt(const QPointF& p) const
{
    // The innermost region under the point: the one with the smallest placement that contains it.
    const Character& c = document_.character(character_);
    QString best;
    int bestArea = 0;
    for (const auto& r : c.regions)
        if (toRect(r.placement).contains(p) && (best.isEmpty() || r.placement.area() < bestArea)) {
            best = QString::fromStdString(r.name);
            bestArea = r.placement.area();
        }
    return best;
}

int RegionView::cornerAt(const QPointF& p) const
{
    if (selected_.isEmpty())
        return -1;
    return cornerOf(regionNamed(document_.character(character_), selected_.toStdString()).placement, p);
}

int RegionView::cornerOf(const cv::Rect& box, const QPointF& p) const
{
    const QRectF r = toRect(box);
    const QPointF corners[] = {r.topLeft(), r.topRight(), r.bottomRight(), r.bottomLeft()};
    for (int i = 0; i < 4; ++i)
        if (std::hypot(p.x() - corners[i].x(), p.y() - corners[i].y()) <= tolerance())
            return i;
    return -1;
}

int RegionView::vertexAt(const QPointF& p) const
{
    const auto outline = selectedOutline();
    for (std::size_t i = 0; i < outline.size(); ++i)
        if (std::hypot(p.x() - outline[i].x - 0.5, p.y() - outline[i].y - 0.5) <= tolerance())
            return static_cast<int>(i);
    return -1;
}

cv::Rect RegionView::draggedCorner(const cv::Rect& s, int handle, const QPointF& p) const
{
    // The corner opposite the dragged one stays where it is.
    const QPointF fixed = handle == 0   ? QPointF(s.br().x, s.br().y)
                          : handle == 1 ? QPointF(s.x, s.br().y)
                          : handle == 2 ? QPointF(s.x, s.y)
                                        : QPointF(s.br().x, s.y);
    const QPointF q(std::clamp(p.x(), 0.0, double(canvas_.width)), std::clamp(p.y(), 0.0, double(canvas_.height)));
    const cv::Rect r(cv::Point(int(std::lround(std::min(fixed.x(), q.x()))), int(std::lround(std::min(fixed.y(), q.y())))),
                     cv::Point(int(std::lround(std::max(fixed.x(), q.x()))), int(std::lround(std::max(fixed.y(), q.y())))));
    return clampToCanvas(r);
}

void RegionView::pressMouthArea(const QPointF& p, Qt::KeyboardModifiers modifiers)
{
    const MouthShapes& mouth = document_.character(character_).mouth;
    if (mouth.area.empty())
        return; // the first mouth drawing gives the character its area
    const int corner = cornerOf(mouth.area, p);
    if (corner < 0 && !toRect(mouth.area).contains(p))
        return;
    drag_.kind = corner >= 0 ? Drag::ResizeMouth : Drag::MoveMouth;
    drag_.handle = corner;
    drag_.mouth = mouth;
    drag_.placement = mouth.area;
    drag_.art = scaleArt_ != bool(modifiers & Qt::ShiftModifier) ? PlacementArt::Scale : PlacementArt::Keep;
}

cv::Rect RegionView::clampToCanvas(cv::Rect r) const
{
    r.width = std::clamp(r.width, 4, canvas_.width);
    r.height = std::clamp(r.height, 4, canvas_.height);
    r.x = std::clamp(r.x, 0, canvas_.width - r.width);
    r.y = std::clamp(r.y, 0, canvas_.height - r.height);
    return r;
}

void RegionView::pushMask(const cv::Mat1b& mask, int gesture, const QString& text)
{
    if (cv::countNonZero(mask) == 0)
        return; // a region needs a non-empty mask: the edit that would empty it is not made
    document_.push(new SetMaskCommand(document_, character_, selected_.toStdString(), mask, gesture, text));
}

void RegionView::mousePressEvent(QMouseEvent* event)
{
    if (event->button() == Qt::MiddleButton) {
        drag_ = {};
        drag_.kind = Drag::Pan;
        drag_.panFrom = event->position().toPoint();
        viewport()->setCursor(Qt::ClosedHandCursor);
        return;
    }
    if (character_ <= 0 || canvas_.empty())
        return;
    const QPointF p = mapToScene(event->position().toPoint());
    const bool editable = !document_.isReadOnly();
    drag_ = {};
    drag_.start = p;
    drag_.gesture = nextGesture();
    if (tool_ == Tool::Vertices && !selected_.isEmpty()) {
        const int v = vertexAt(p);
        if (v >= 0 && event->button() == Qt::RightButton && editable) {
            auto poly = selectedOutline();
            if (poly.size() > 3) {
                const cv::Rect pl = regionNamed(document_.character(character_), selected_.toStdString()).placement;
                poly.erase(poly.begin() + v);
                for (auto& pt : poly)
                    pt -= pl.tl();
                pushMask(maskFromPolygon(poly, pl.size()), drag_.gesture, tr("Delete a vertex of %1").arg(selected_));
            }
            return;
        }
        if (v >= 0 && event->button() == Qt::LeftButton && editable) {
            drag_.kind = Drag::Vertex;
            drag_.handle = v;
            drag_.polygon = selectedOutline();
            return;
        }
    }
    if (event->button() != Qt::LeftButton)
        return;
    if ((tool_ == Tool::Paint || tool_ == Tool::Erase) && !selected_.isEmpty() && editable) {
        const CharacterRegion& r = regionNamed(document_.character(character_), selected_.toStdString());
        drag_.kind = Drag::Paint;
        drag_.mask = r.mask.clone();
        drag_.placement = r.placement;
        drag_.stroke.push_back(cv::Point(int(std::floor(p.x())), int(std::floor(p.y()))) - r.placement.tl());
        cv::Mat1b mask = drag_.mask.clone();
        paintMask(mask, drag_.stroke, brush_, tool_ == Tool::Erase);
        pushMask(mask, drag_.gesture, tool_ == Tool::Erase ? tr("Erase mask of %1").arg(selected_)
                                                            : tr("Paint mask of %1").arg(selected_));
        return;
    }
    if (tool_ == Tool::MouthArea && editable) {
        pressMouthArea(p, event->modifiers());
        return;
    }
    if (tool_ != Tool::Select)
        return;
    const int corner = cornerAt(p);
    if (corner >= 0 && editable) {
        drag_.kind = Drag::Resize;
        drag_.handle = corner;
        drag_.region = regionNamed(document_.character(character_), selected_.toStdString());
        drag_.placement = drag_.region->placement;
        drag_.art = scaleArt_ != bool(event->modifiers() & Qt::ShiftModifier) ? PlacementArt::Scale : PlacementArt::Keep;
        return;
    }
    const QString hit = regionAt(p);
    if (!hit.isEmpty() && hit != selected_ &&
        !(selected_.size() && toRect(regionNamed(document_.character(character_), selected_.toStdString()).placement).contains(p)))
        selectRegion(hit);
    else if (hit.isEmpty())
        selectRegion({});
    if (!selected_.isEmpty() && editable) {
        drag_.kind = Drag::Move;
        drag_.region = regionNamed(document_.character(character_), selected_.toStdString());
        drag_.placement = drag_.region->placement;
    }
}

void RegionView::mouseMoveEvent(QMouseEvent* event)
{
    if (drag_.kind == Drag::Pan) {
        const QPoint d = event->position().toPoint() - drag_.panFrom;
        drag_.panFrom = event->position().toPoint();
        horizontalScrollBar()->setValue(horizontalScrollBar()->value() - d.x());
        verticalScrollBar()->setValue(verticalScrollBar()->value() - d.y());
        return;
    }
    if (drag_.kind == Drag::None || character_ <= 0)
        return;
    const QPointF p = mapToScene(event->position().toPoint());
    const std::string region = selected_.toStdString();
    switch (drag_.kind) {
    case Drag::Move: {
        const QPointF d = p - drag_.start;
        cv::Rect r = drag_.placement;
        r.x += int(std::lround(d.x()));
        r.y += int(std::lround(d.y()));
        r = clampToCanvas(r);
        if (r != regionNamed(document_.character(character_), region).placement)
            document_.push(new MoveRegionCommand(document_, character_, *drag_.region, r, PlacementArt::Keep,
                                                 drag_.gesture));
        break;
    }
    case Drag::MoveMouth:
    case Drag::ResizeMouth: {
        cv::Rect r = drag_.placement;
        if (drag_.kind == Drag::MoveMouth) {
            r.x += int(std::lround(p.x() - drag_.start.x()));
            r.y += int(std::lround(p.y() - drag_.start.y()));
            r = clampToCanvas(r);
        } else {
            r = draggedCorner(drag_.placement, drag_.handle, p);
        }
        // Kept art must keep some of its mask (as a region's box: the area is never empty).
        const PlacementArt art = drag_.kind == Drag::MoveMouth ? PlacementArt::Keep : drag_.art;
        if (art == PlacementArt::Keep && drag_.kind == Drag::ResizeMouth &&
            (r & (cv::boundingRect(drag_.mouth->mask) + drag_.placement.tl())).empty())
            break;
        if (r != document_.character(character_).mouth.area)
            document_.push(new MoveMouthAreaCommand(document_, character_, *drag_.mouth, r, art, drag_.gesture));
        break;
    }
    case Drag::Resize: {
        const cv::Rect r = draggedCorner(drag_.placement, drag_.handle, p);
        // A box that keeps its art must still hold some of its mask (a region is never empty): it stops there.
        if (drag_.art == PlacementArt::Keep &&
            (r & (cv::boundingRect(drag_.region->mask) + drag_.region->placement.tl())).empty())
            break;
        if (r != regionNamed(document_.character(character_), region).placement)
            document_.push(new MoveRegionCommand(document_, character_, *drag_.region, r, drag_.art, drag_.gesture));
        break;
    }
    case Drag::Vertex: {
        const cv::Rect pl = regionNamed(document_.character(character_), region).placement;
        auto poly = drag_.polygon;
        poly[std::size_t(drag_.handle)] = {std::clamp(int(std::floor(p.x())), pl.x, pl.br().x - 1),
                                           std::clamp(int(std::floor(p.y())), pl.y, pl.br().y - 1)};
        drag_.polygon = poly;
        for (auto& pt : poly)
            pt -= pl.tl();
        pushMask(maskFromPolygon(poly, pl.size()), drag_.gesture, tr("Move a vertex of %1").arg(selected_));
        break;
    }
    case Drag::Paint: {
        drag_.stroke.push_back(cv::Point(int(std::floor(p.x())), int(std::floor(p.y()))) - drag_.placement.tl());
        cv::Mat1b mask = drag_.mask.clone();
        paintMask(mask, drag_.stroke, brush_, tool_ == Tool::Erase);
        pushMask(mask, drag_.gesture, tool_ == Tool::Erase ? tr("Erase mask of %1").arg(selected_)
                                                            : tr("Paint mask of %1").arg(selected_));
        break;
    }
    default: break;
    }
}

void RegionView::mouseReleaseEvent(QMouseEvent*)
{
    if (drag_.kind == Drag::Pan)
        setTool(tool_);
    drag_ = {};
}

void RegionView::mouseDoubleClickEvent(QMouseEvent* event)
{
    if (tool_ != Tool::Vertices || selected_.isEmpty() || document_.isReadOnly() || event->button() != Qt::LeftButton)
        return;
    const QPointF p = mapToScene(event->position().toPoint());
    auto poly = selectedOutline();
    if (poly.size() < 2)
        return;
    std::size_t best = 0;
    double bestD = 1e18;
    for (std::size_t i = 0; i < poly.size(); ++i) {
        const auto& a = poly[i];
        const auto& b = poly[(i + 1) % poly.size()];
        const double d = distanceToSegment(p, QPointF(a.x + 0.5, a.y + 0.5), QPointF(b.x + 0.5, b.y + 0.5));
        if (d < bestD) {
            bestD = d;
            best = i;
        }
    }
    if (bestD > tolerance())
        return;
    const cv::Rect pl = regionNamed(document_.character(character_), selected_.toStdString()).placement;
    poly.insert(poly.begin() + long(best) + 1, cv::Point(int(std::floor(p.x())), int(std::floor(p.y()))));
    for (auto& pt : poly)
        pt -= pl.tl();
    pushMask(maskFromPolygon(poly, pl.size()), nextGesture(), tr("Add a vertex to %1").arg(selected_));
}

void RegionView::wheelEvent(QWheelEvent* event)
{
    const double steps = event->angleDelta().y() / 120.0;
    if (steps != 0)
        zoomBy(std::pow(1.15, steps));
}

void RegionView::drawForeground(QPainter* painter, const QRectF&)
{
    if (character_ <= 0 || canvas_.empty())
        return;
    const Character& c = document_.character(character_);
    const double px = 1.0 / std::max(1e-6, transform().m11()); // one screen pixel in canvas units
    for (std::size_t i = 0; i < c.regions.size(); ++i) {
        const CharacterRegion& r = c.regions[i];
        const bool sel = QString::fromStdString(r.name) == selected_;
        const QPolygonF outline = toPolygon(maskOutline(r.mask), r.placement.tl());
        painter->setPen(QPen(regionColour(i, sel ? 255 : 200), (sel ? 2.0 : 1.2) * px));
        painter->setBrush(regionColour(i, sel ? 40 : 55));
        painter->drawPolygon(outline);
        painter->setBrush(Qt::NoBrush);
        painter->setPen(QPen(regionColour(i, sel ? 255 : 140), px, sel ? Qt::SolidLine : Qt::DashLine));
        painter->drawRect(toRect(r.placement));
        if (sel || tool_ == Tool::Select) {
            QFont f = painter->font();
            f.setPointSizeF(std::max(1.0, 8.5 * px));
            painter->setFont(f);
            painter->setPen(regionColour(i, 255));
            painter->drawText(QPointF(r.placement.x + 2 * px, r.placement.y - 3 * px), QString::fromStdString(r.name));
        }
        if (!sel)
            continue;
        const double h = 4 * px;
        painter->setPen(QPen(Qt::white, px));
        painter->setBrush(regionColour(i, 255));
        if (tool_ == Tool::Select) {
            const QRectF rr = toRect(r.placement);
            for (const QPointF& corner : {rr.topLeft(), rr.topRight(), rr.bottomRight(), rr.bottomLeft()})
                painter->drawRect(QRectF(corner - QPointF(h, h), QSizeF(2 * h, 2 * h)));
        } else if (tool_ == Tool::Vertices) {
            for (const QPointF& v : outline)
                painter->drawEllipse(v, h, h);
        }
    }
    // The mouth area with the Mouth area tool: its box, its mask's outline and its handles, in white.
    if (tool_ == Tool::MouthArea && !c.mouth.area.empty()) {
        const QRectF area = toRect(c.mouth.area);
        painter->setBrush(QColor(255, 255, 255, 40));
        painter->setPen(QPen(Qt::white, 1.5 * px));
        painter->drawPolygon(toPolygon(maskOutline(c.mouth.mask), c.mouth.area.tl()));
        painter->setBrush(Qt::NoBrush);
        painter->setPen(QPen(Qt::white, px, Qt::DashLine));
        painter->drawRect(area);
        QFont f = painter->font();
        f.setPointSizeF(std::max(1.0, 8.5 * px));
        painter->setFont(f);
        painter->setPen(Qt::white);
        painter->drawText(QPointF(area.x() + 2 * px, area.y() - 3 * px), tr("mouth area"));
        const double h = 4 * px;
        painter->setPen(QPen(Qt::black, px));
        painter->setBrush(Qt::white);
        for (const QPointF& corner : {area.topLeft(), area.topRight(), area.bottomRight(), area.bottomLeft()})
            painter->drawRect(QRectF(corner - QPointF(h, h), QSizeF(2 * h, 2 * h)));
    }
}

} // namespace coart::ui
