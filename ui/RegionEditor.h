#pragma once
// RegionEditor — the region editor panel of the character editor: the RegionView canvas with its tool bar
// (select/move/resize, mask vertices, paint, erase, brush size, zoom), the character's feather width, and the
// compositing order as a list the artist reorders by dragging (bottom first: later regions are drawn on top).
#include <QWidget>

class QListWidget;
class QSpinBox;

namespace coart::ui {

class ProjectDocument;
class RegionView;

class RegionEditor : public QWidget {
    Q_OBJECT
public:
    explicit RegionEditor(ProjectDocument& document, QWidget* parent = nullptr);

    void setCharacter(long long id);
    RegionView* view() const { return view_; }
    QListWidget* orderList() const { return order_; }
    QSpinBox* featherBox() const { return feather_; }

signals:
    void regionSelected(const QString& region);

private:
    void refresh();
    void orderChanged();

    ProjectDocument& document_;
    long long character_ = 0;
    RegionView* view_;
    QListWidget* order_;
    QSpinBox* feather_;
    bool refreshing_ = false;
};

} // namespace coart::ui
