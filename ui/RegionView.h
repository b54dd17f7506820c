#pragma once
// RegionView — the region editor's canvas: a QGraphicsView over the character's neutral image with every region's
// placement and mask outline drawn over it, the selected one with its handles and its feathered edge tinted (the
// alpha ramp of paper §6 as the compositor will apply it). Its tools:
//   Select    click a region to select it; drag inside it to move it (its mask and drawings go with it), drag a
//             corner handle to resize its box: the mask and drawings stay where they are on the canvas unless
//             "Scale art" is on (or Shift is held, which inverts it), when they are scaled with the box
//   Vertices  drag a vertex of the mask's outline; double-click an edge to add one; right-click one to delete it
//   Paint / Erase   paint the mask in or out with a round brush
//   Mouth area      drag inside the mouth area (where the mouth shapes are drawn, core/render/MouthShapes.h) to
//             move it with its drawings, drag a corner to resize it: the drawings stay or scale as a region's do
// Wheel zooms about the cursor, the middle button pans. Each drag is one command on the document (repeated
// moves merge), so the view itself never changes the character: it redraws when the document says it changed.
#include <QGraphicsView>

#include "core/render/Character.h"
#include "core/render/CharacterEditing.h"

#include <opencv2/core.hpp>

#include <optional>

#include <string>
#include <vector>

class QGraphicsPixmapItem;

namespace coart::ui {

class ProjectDocument;

class RegionView : public QGraphicsView {
    Q_OBJECT
public:
    enum class Tool { Select, Vertices, Paint, Erase, MouthArea };

    explicit RegionView(ProjectDocument& document, QWidget* parent = nullptr);

    void setCharacter(long long id);
    void setTool(Tool tool);
    Tool tool() const { return tool_; }
    void setBrushRadius(int pixels) { brush_ = pixels; }
    /// Whether a corner drag scales the region's mask and drawings with its box (off: they keep their place).
    void setScaleArt(bool scale) { scaleArt_ = scale; }
    bool scaleArt() const { return scaleArt_; }
    void selectRegion(const QString& region);
    const QString& selectedRegion() const { return selected_; }
    /// The selected region's mask outline in canvas coordinates (what the vertex tool edits).
    std::vector<cv::Point> selectedOutline() const;

    void zoomToFit();
    void zoomBy(double factor);

signals:
    void regionSelected(const QString& region);

protected:
    void mousePressEvent(QMouseEvent* event) override;
    void mouseMoveEvent(QMouseEvent* event) override;
    void mouseReleaseEvent(QMouseEvent* event) override;
    void mouseDoubleClickEvent(QMouseEvent* event) override;
    void wheelEvent(QWheelEvent* event) override;
    void drawForeground(QPainter* painter, const QRectF& rect) override;
    void resizeEvent(QResizeEvent* event) override;

private:
    struct Drag {
        enum Kind { None, Move, Resize, Vertex, Paint, Pan, MoveMouth, ResizeMouth } kind = None;
        QPointF start;
        QPoint panFrom;
        cv::Rect placement;
        std::optional<CharacterRegion> region; ///< the region when a move or resize began
        std::optional<MouthShapes> mouth;      ///< the mouth when a move or resize of its area began
        int handle = -1; ///< corner (0 tl, 1 tr, 2 br, 3 bl) or vertex
        PlacementArt art = PlacementArt::Keep; ///< what a resize does to the art
        std::vector<cv::Point> polygon;
        cv::Mat1b mask;
        std::vector<cv::Point> stroke;
        int gesture = 0;
    };

    void refresh();
    void refreshFeather();
    QString regionAt(const QPointF& p) const;
    int cornerAt(const QPointF& p) const;
    int cornerOf(const cv::Rect& box, const QPointF& p) const; ///< the corner of `box` under `p`, or -1
    /// `box` with corner `handle` dragged to `p`, the opposite corner fixed, inside the canvas.
    cv::Rect draggedCorner(const cv::Rect& box, int handle, const QPointF& p) const;
    void pressMouthArea(const QPointF& p, Qt::KeyboardModifiers modifiers);
    int vertexAt(const QPointF& p) const;
    double tolerance() const; ///< a handle's reach, in canvas pixels at the current zoom
    void pushMask(const cv::Mat1b& mask, int gesture, const QString& text);
    cv::Rect clampToCanvas(cv::Rect r) const;

    ProjectDocument& document_;
    long long character_ = 0;
    QString selected_;
    Tool tool_ = Tool::Select;
    int brush_ = 6;
    bool scaleArt_ = false;
    QGraphicsPixmapItem* neutral_;
    QGraphicsPixmapItem* feather_;
    cv::Size canvas_;
    Drag drag_;
    bool fitted_ = true; ///< the view follows its size (fit) until the user zooms
};

} // namespace coart::ui
