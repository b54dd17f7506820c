#include "ui/PosePreview.h"

#include "core/Error.h"
#include "core/render/CharacterEditing.h"
#include "ui/ImageConvert.h"
#include "ui/ProjectDocument.h"
#include "ui/WheelGuard.h"

#include <QComboBox>
#include <QElapsedTimer>
#include <QFormLayout>
#include <QGroupBox>
#include <QLabel>
#include <QResizeEvent>
#include <QScrollArea>
#include <QSlider>
#include <QVBoxLayout>

namespace coart::ui {

namespace {

QString q(const std::string& s) { return QString::fromStdString(s); }

} // namespace

PosePreview::PosePreview(ProjectDocument& document, QWidget* parent)
    : QWidget(parent), document_(document), image_(new QLabel(this)), timing_(new QLabel(this)),
      blend_(new QComboBox(this)), controls_(new QWidget)
{
    setObjectName("posePreview");
    auto* layout = new QVBoxLayout(this);
    image_->setObjectName("poseImage");
    image_->setAlignment(Qt::AlignCenter);
    image_->setMinimumSize(200, 200);
    image_->setSizePolicy(QSizePolicy::Ignored, QSizePolicy::Ignored);
    image_->setStyleSheet("background: #3a3a3a;");
    layout->addWidget(image_, 3);
    auto* row = new QHBoxLayout;
    blend_->setObjectName("blendMode");
    blend_->addItem(tr("Hard (nearest state)"), int(BlendMode::Hard));
    blend_->addItem(tr("Linear (two nearest)"), int(BlendMode::Linear));
    connect(blend_, &QComboBox::currentIndexChanged, this,
            [this](int i) { setBlendMode(static_cast<BlendMode>(blend_->itemData(i).toInt())); });
    row->addWidget(new QLabel(tr("Blend:"), this));
    row->addWidget(blend_, 1);
    timing_->setObjectName("poseTiming");
    row->addWidget(timing_);
    layout->addLayout(row);
    auto* scroll = new QScrollArea(this);
    scroll->setWidgetResizable(true);
    // The controls follow the panel's width (no sideways scrolling to reach a state box).
    scroll->setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
    scroll->setWidget(controls_);
    layout->addWidget(scroll, 2);
    levels_.assign(document_.faceTemplate().muscles.size(), 0.0);
    connect(&document_, &ProjectDocument::characterChanged, this, [this](long long id, const QString& region) {
        if (id != character_)
            return;
        if (region.isEmpty())
            rebuildControls(); // the regions may have been reordered or the character renamed
        recompose(true);
    });
    connect(&document_, &ProjectDocument::removed, this, [this](db::EntityKind kind, long long id) {
        if (kind == db::EntityKind::Character && id == character_)
            setCharacter(0);
    });
    connect(&document_, &ProjectDocument::reset, this, [this] {
        rebuildControls();
        recompose(true);
    });
}

void PosePreview::setCharacter(long long id)
{
    character_ = id;
    forced_.clear();
    if (id <= 0) {
        compositor_.reset();
        frame_.release();
        image_->clear();
    }
    rebuildControls();
    recompose(true);
}

void PosePreview::rebuildControls()
{
    delete controls_->layout();
    for (QWidget* w : controls_->findChildren<QWidget*>(Qt::FindDirectChildrenOnly))
        w->deleteLater();
    sliders_.clear();
    pickers_.clear();
    auto* layout = new QVBoxLayout(controls_);
    if (character_ <= 0)
        return;
    const Character* c = nullptr;
    try {
        c = &document_.character(character_);
    } catch (const Error&) {
        return;
    }
    const FaceTemplate& t = document_.faceTemplate();
    for (const CharacterRegion& r : c->regions) {
        auto* box = new QGroupBox(q(r.name), controls_);
        auto* form = new QFormLayout(box);
        form->setContentsMargins(6, 2, 6, 2);
        form->setRowWrapPolicy(QFormLayout::WrapLongRows); // a narrow panel puts a control under its label
        auto* picker = new QComboBox(box);
        picker->setObjectName(QString("state-%1").arg(q(r.name)));
        WheelGuard::install(picker);
        picker->setSizeAdjustPolicy(QComboBox::AdjustToMinimumContentsLengthWithIcon);
        picker->setMinimumContentsLength(6);
        picker->addItem(tr("from the sliders"), QVariant::fromValue(QPoint(-1, -1)));
        picker->addItem(tr("neutral"), QVariant::fromValue(QPoint(-1, 0)));
        for (std::size_t i = 0; i < r.muscles.size(); ++i)
            for (int k = 1; k <= r.states[i]; ++k)
                picker->addItem(tr("%1 %2").arg(q(t.muscles[std::size_t(r.muscles[i])].name)).arg(k),
                                QVariant::fromValue(QPoint(r.muscles[i], k)));
        if (const auto f = forced_.find(r.name); f != forced_.end())
            picker->setCurrentIndex(std::max(0, picker->findData(QVariant::fromValue(QPoint(f->second.first, f->second.second)))));
        const std::string name = r.name;
        connect(picker, &QComboBox::activated, this, [this, picker, name](int i) {
            const QPoint p = picker->itemData(i).toPoint();
            setRegionState(q(name), p.x(), p.y());
        });
        form->addRow(tr("state"), picker);
        pickers_[r.name] = picker;
        for (int m : r.muscles) {
            auto* slider = new QSlider(Qt::Horizontal, box);
            slider->setObjectName(QString("level-%1").arg(m));
            slider->setRange(0, 100);
            WheelGuard::install(slider);
            slider->setValue(static_cast<int>(std::lround(levels_[std::size_t(m)] * 100)));
            connect(slider, &QSlider::valueChanged, this, [this, m](int v) {
                levels_[std::size_t(m)] = v / 100.0;
                recompose(false);
            });
            form->addRow(q(t.muscles[std::size_t(m)].name), slider);
            sliders_[m] = slider;
        }
        layout->addWidget(box);
    }
    layout->addStretch();
}

void PosePreview::setLevel(int muscle, double level)
{
    if (muscle < 0 || muscle >= int(levels_.size()))
        return;
    if (const auto s = sliders_.find(muscle); s != sliders_.end())
        s->second->setValue(static_cast<int>(std::lround(level * 100))); // recomposes through valueChanged
    levels_[std::size_t(muscle)] = level;
    recompose(false);
}

void PosePreview::setRegionState(const QString& region, int muscle, int state)
{
    if (state < 0)
        forced_.erase(region.toStdString());
    else
        forced_[region.toStdString()] = {muscle, state};
    recompose(false);
}

void PosePreview::setBlendMode(BlendMode mode)
{
    mode_ = mode;
    blend_->setCurrentIndex(blend_->findData(int(mode)));
    recompose(false);
}

void PosePreview::showFrame()
{
    if (frame_.empty())
        return;
    const QImage img = toQImage(frame_);
    image_->setPixmap(QPixmap::fromImage(img.scaled(image_->size(), Qt::KeepAspectRatio, Qt::SmoothTransformation)));
}

void PosePreview::resizeEvent(QResizeEvent* event)
{
    QWidget::resizeEvent(event);
    showFrame();
}

std::vector<RegionMix> PosePreview::mixes() const
{
    const Character& c = compositor_->character();
    std::vector<RegionMix> out = characterMix(c, levels_, mode_);
    for (std::size_t r = 0; r < c.regions.size(); ++r)
        if (const auto f = forced_.find(c.regions[r].name); f != forced_.end())
            out[r] = f->second.second == 0 ? RegionMix{} : RegionMix{StateWeight{f->second.first, f->second.second, 1.0}};
    return out;
}

void PosePreview::recompose(bool characterChanged)
{
    QElapsedTimer timer;
    timer.start();
    try {
        if (characterChanged || !compositor_) {
            compositor_.reset();
            if (character_ <= 0)
                return;
            shown_ = document_.character(character_);
            compositor_ = std::make_unique<Compositor>(shown_);
        }
        frame_ = compositor_->compose(mixes());
    } catch (const std::exception& e) {
        compositor_.reset();
        frame_.release();
        image_->setText(q(e.what()));
        return;
    }
    showFrame();
    lastRefreshMs_ = timer.nsecsElapsed() / 1e6;
    timing_->setText(tr("%1 ms").arg(lastRefreshMs_, 0, 'f', 1));
    emit refreshed(lastRefreshMs_);
}

} // namespace coart::ui
