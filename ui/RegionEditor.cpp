#include "ui/RegionEditor.h"

#include "core/Error.h"
#include "ui/ProjectDocument.h"
#include "ui/RegionView.h"
#include "ui/commands/CharacterCommands.h"

#include <QActionGroup>
#include <QHBoxLayout>
#include <QLabel>
#include <QListWidget>
#include <QSpinBox>
#include <QSplitter>
#include <QToolBar>
#include <QVBoxLayout>

namespace coart::ui {

RegionEditor::RegionEditor(ProjectDocument& document, QWidget* parent)
    : QWidget(parent), document_(document), view_(new RegionView(document, this)), order_(new QListWidget(this)),
      feather_(new QSpinBox(this))
{
    setObjectName("regionEditor");
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    auto* tools = new QToolBar(this);
    tools->setObjectName("regionTools");
    auto* group = new QActionGroup(this);
    const auto tool = [&](const char* name, const QString& text, const QString& tip, RegionView::Tool t, const QKeySequence& key) {
        QAction* a = tools->addAction(text);
        a->setObjectName(name);
        a->setToolTip(tip);
        a->setCheckable(true);
        a->setShortcut(key);
        group->addAction(a);
        connect(a, &QAction::triggered, this, [this, t] { view_->setTool(t); });
        return a;
    };
    tool("toolSelect", tr("Select"), tr("Select, move and resize regions (S)"), RegionView::Tool::Select, Qt::Key_S)->setChecked(true);
    tool("toolVertices", tr("Vertices"), tr("Drag mask vertices; double-click an edge to add one, right-click one to delete it (V)"),
         RegionView::Tool::Vertices, Qt::Key_V);
    tool("toolPaint", tr("Paint"), tr("Paint the mask in (B)"), RegionView::Tool::Paint, Qt::Key_B);
    tool("toolErase", tr("Erase"), tr("Erase the mask (E)"), RegionView::Tool::Erase, Qt::Key_E);
    auto* brush = new QSpinBox(this);
    brush->setObjectName("brushRadius");
    brush->setRange(1, 64);
    brush->setValue(6);
    brush->setSuffix(tr(" px"));
    brush->setToolTip(tr("Brush radius"));
    connect(brush, &QSpinBox::valueChanged, view_, &RegionView::setBrushRadius);
    tools->addWidget(new QLabel(tr(" brush "), this));
    tools->addWidget(brush);
    layout->addWidget(tools);
    // A second row for the view and the resize rule: in one row, Fit and the zoom buttons were cut off behind
    // the tool bar's extension arrow in a pane of ordinary width.
    // The mouth area is a tool of the first group (one tool at a time) shown on the second row, where there is room.
    QAction* mouthTool = tool("toolMouthArea", tr("Mouth area"),
                              tr("Move the mouth area (where the mouth shapes are drawn) with its drawings; drag a "
                                 "corner to resize it (M)"),
                              RegionView::Tool::MouthArea, Qt::Key_M);
    tools->removeAction(mouthTool);
    auto* viewTools = new QToolBar(this);
    viewTools->setObjectName("regionViewTools");
    QAction* scaleArt = viewTools->addAction(tr("Scale art"));
    scaleArt->setObjectName("scaleArt");
    scaleArt->setCheckable(true);
    scaleArt->setToolTip(tr("Resizing a region's box scales its mask and drawings with it (Shift while dragging does "
                            "the opposite). Off: they stay where they are on the canvas."));
    connect(scaleArt, &QAction::toggled, view_, &RegionView::setScaleArt);
    viewTools->addSeparator();
    viewTools->addAction(mouthTool);
    viewTools->addSeparator();
    viewTools->addAction(tr("Fit"), view_, &RegionView::zoomToFit)->setObjectName("zoomFit");
    viewTools->addAction(tr("+"), view_, [this] { view_->zoomBy(1.25); })->setToolTip(tr("Zoom in"));
    viewTools->addAction(tr("−"), view_, [this] { view_->zoomBy(0.8); })->setToolTip(tr("Zoom out"));
    layout->addWidget(viewTools);

    auto* split = new QSplitter(Qt::Horizontal, this);
    split->addWidget(view_);
    auto* side = new QWidget(split);
    auto* sl = new QVBoxLayout(side);
    sl->setContentsMargins(4, 0, 0, 0);
    auto* orderTitle = new QLabel(tr("Compositing order (bottom first; drag to reorder)"), side);
    orderTitle->setWordWrap(true);
    sl->addWidget(orderTitle);
    order_->setObjectName("regionOrder");
    order_->setDragDropMode(QAbstractItemView::InternalMove);
    order_->setDefaultDropAction(Qt::MoveAction);
    sl->addWidget(order_, 1);
    auto* fl = new QHBoxLayout;
    fl->addWidget(new QLabel(tr("Feather"), side));
    feather_->setObjectName("feather");
    feather_->setRange(0, 64);
    feather_->setSuffix(tr(" px"));
    feather_->setToolTip(tr("Width of the alpha ramp at every mask's edge (paper §6: 10 px)"));
    fl->addWidget(feather_);
    sl->addLayout(fl);
    split->addWidget(side);
    split->setStretchFactor(0, 1);
    split->setStretchFactor(1, 0);
    side->setMaximumWidth(160);
    split->setSizes({600, 140});
    layout->addWidget(split, 1);

    connect(view_, &RegionView::regionSelected, this, [this](const QString& region) {
        const auto items = order_->findItems(region, Qt::MatchExactly);
        if (!items.isEmpty())
            order_->setCurrentItem(items.first());
        emit regionSelected(region);
    });
    connect(order_, &QListWidget::currentTextChanged, this, [this](const QString& region) {
        if (!refreshing_)
            view_->selectRegion(region);
    });
    connect(order_->model(), &QAbstractItemModel::rowsMoved, this, &RegionEditor::orderChanged);
    connect(feather_, &QSpinBox::valueChanged, this, [this](int px) {
        if (refreshing_ || character_ <= 0 || px == document_.character(character_).featherPixels)
            return;
        document_.push(new SetFeatherCommand(document_, character_, px));
    });
    connect(&document_, &ProjectDocument::characterChanged, this, [this](long long id, const QString& region) {
        if (id == character_ && region.isEmpty())
            refresh();
    });
}

void RegionEditor::setCharacter(long long id)
{
    character_ = id;
    view_->setCharacter(id);
    refresh();
}

void RegionEditor::refresh()
{
    refreshing_ = true;
    const QString selected = view_->selectedRegion();
    order_->clear();
    try {
        if (character_ > 0) {
            const Character& c = document_.character(character_);
            for (const auto& r : c.regions)
                order_->addItem(QString::fromStdString(r.name));
            feather_->setValue(c.featherPixels);
        }
    } catch (const Error&) {
    }
    const bool writable = !document_.isReadOnly();
    order_->setDragDropMode(writable ? QAbstractItemView::InternalMove : QAbstractItemView::NoDragDrop);
    feather_->setEnabled(writable);
    const auto items = order_->findItems(selected, Qt::MatchExactly);
    if (!items.isEmpty())
        order_->setCurrentItem(items.first());
    refreshing_ = false;
}

void RegionEditor::orderChanged()
{
    if (refreshing_ || character_ <= 0)
        return;
    std::vector<std::string> order;
    for (int i = 0; i < order_->count(); ++i)
        order.push_back(order_->item(i)->text().toStdString());
    // Deferred: the list is still inside its own drop handling.
    QMetaObject::invokeMethod(this, [this, order] {
        if (!document_.push(new SetRegionOrderCommand(document_, character_, order)))
            refresh();
    }, Qt::QueuedConnection);
}

} // namespace coart::ui
