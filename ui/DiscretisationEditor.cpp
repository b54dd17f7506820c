#include "ui/DiscretisationEditor.h"

#include "core/Error.h"
#include "core/render/CharacterEditing.h"
#include "core/render/CharacterFolder.h"
#include "core/render/SampleArt.h"
#include "db/ProjectEntities.h"
#include "ui/ClipFramePicker.h"
#include "ui/Counted.h"
#include "ui/ImageConvert.h"
#include "ui/ProjectDocument.h"
#include "ui/StateSlot.h"
#include "ui/StudioPrompts.h"
#include "core/svg/SvgRasterizer.h"
#include "ui/commands/CharacterCommands.h"

#include <QDragEnterEvent>
#include <QDropEvent>
#include <QFileInfo>
#include <QMimeData>
#include <QGridLayout>
#include <QLabel>
#include <QPushButton>
#include <QToolButton>
#include <QVBoxLayout>

#include <functional>

namespace coart::ui {

namespace {

QString q(const std::string& s) { return QString::fromStdString(s); }

/// The row of slots of one muscle: dropping several files anywhere on it fills from state 1.
class MuscleRowLabel : public QLabel {
public:
    MuscleRowLabel(const QString& text, std::function<void(const QStringList&)> onDrop, QWidget* parent)
        : QLabel(text, parent), onDrop_(std::move(onDrop))
    {
        setAcceptDrops(true);
        setWordWrap(true);
    }

protected:
    void dragEnterEvent(QDragEnterEvent* e) override
    {
        if (!StateSlot::artFiles(e->mimeData()).isEmpty())
            e->acceptProposedAction();
    }
    void dropEvent(QDropEvent* e) override
    {
        const QStringList files = StateSlot::artFiles(e->mimeData());
        if (files.isEmpty())
            return;
        e->acceptProposedAction();
        onDrop_(files);
    }

private:
    std::function<void(const QStringList&)> onDrop_;
};

} // namespace

DiscretisationEditor::DiscretisationEditor(ProjectDocument& document, const StudioPrompts* prompts, QWidget* parent)
    : QScrollArea(parent), document_(document), prompts_(prompts), content_(new QWidget), grid_(new QGridLayout(content_))
{
    setObjectName("discretisationEditor");
    // Not resizable: the content keeps the size its rows need, and the area scrolls when the pane is smaller.
    setWidgetResizable(false);
    setWidget(content_);
    grid_->setAlignment(Qt::AlignTop | Qt::AlignLeft);
    // The content never shrinks below what the rows need: the scroll area scrolls instead of overlapping them.
    grid_->setSizeConstraint(QLayout::SetMinimumSize);
    connect(&document_, &ProjectDocument::characterChanged, this, [this](long long id, const QString& region) {
        if (id == character_ && (region.isEmpty() || region == region_))
            rebuild();
    });
    connect(&document_, &ProjectDocument::reset, this, &DiscretisationEditor::rebuild);
}

void DiscretisationEditor::setCharacter(long long id)
{
    character_ = id;
    rebuild();
}

void DiscretisationEditor::setRegion(const QString& region)
{
    region_ = region;
    rebuild();
}

StateSlot* DiscretisationEditor::slot(int muscle, int state) const
{
    return content_->findChild<StateSlot*>(QString("slot-%1-%2").arg(muscle).arg(state));
}

QString DiscretisationEditor::sourceText(long long character, int muscle, int state) const
{
    const Character& c = document_.character(character);
    const CharacterRegion& r = regionNamed(c, region_.toStdString());
    const StateSample* s = r.sample(muscle, state);
    if (!s)
        return tr("missing");
    switch (s->provenance.kind) {
    case SampleProvenance::Kind::File: return QFileInfo(q(s->provenance.file)).fileName();
    case SampleProvenance::Kind::Clip: {
        QString clip = tr("clip #%1").arg(s->provenance.clip);
        try {
            if (s->provenance.clip > 0)
                clip = q(db::entityName(document_.project(), db::EntityKind::Clip, s->provenance.clip));
        } catch (const Error&) {
        }
        return tr("%1 @ %2").arg(clip).arg(s->provenance.frame);
    }
    case SampleProvenance::Kind::Generated: return isPlaceholder(c, r, *s) ? tr("neutral") : tr("generated");
    }
    return {};
}

void DiscretisationEditor::rebuild()
{
    // Deferred deletion: a rebuild runs inside a slot's own drop or click handler.
    while (QLayoutItem* item = grid_->takeAt(0)) {
        if (QWidget* w = item->widget()) {
            w->hide();
            w->setObjectName({});
            for (QObject* child : w->findChildren<QObject*>())
                child->setObjectName({});
            w->deleteLater();
        }
        delete item;
    }
    if (character_ <= 0 || region_.isEmpty())
        return;
    const Character* c = nullptr;
    try {
        c = &document_.character(character_);
        regionNamed(*c, region_.toStdString());
    } catch (const Error&) {
        return; // the character or region is gone (deleted, or another character selected meanwhile)
    }
    const CharacterRegion& r = regionNamed(*c, region_.toStdString());
    const FaceTemplate& t = document_.faceTemplate();
    const bool writable = !document_.isReadOnly();
    for (std::size_t i = 0; i < r.muscles.size(); ++i) {
        const int m = r.muscles[i];
        const int row = static_cast<int>(i);
        const QString name = m < int(t.muscles.size()) ? q(t.muscles[std::size_t(m)].name) : QString::number(m);
        const QString effect = m < int(t.muscles.size()) ? q(t.muscles[std::size_t(m)].effect) : QString();
        auto* label = new MuscleRowLabel(QString("<b>%1</b><br><small>%2</small>").arg(name, effect),
                                         [this, m](const QStringList& files) { dropFiles(m, 1, files); }, content_);
        label->setObjectName(QString("row-%1").arg(m));
        label->setFixedWidth(130);
        label->setToolTip(tr("Drop several files here to fill the states in name order"));
        grid_->addWidget(label, row, 0);
        auto* neutral = new StateSlot(m, 0, content_);
        neutral->setPicture(toQImage(c->neutral(r.placement)), tr("neutral"));
        grid_->addWidget(neutral, row, 1);
        for (int k = 1; k <= r.states[i]; ++k) {
            auto* s = new StateSlot(m, k, content_);
            if (const StateSample* sample = r.sample(m, k))
                s->setPicture(toQImage(sample->image), sourceText(character_, m, k));
            s->setAcceptDrops(writable);
            connect(s, &StateSlot::filesDropped, this, [this, m, k](const QStringList& files) { dropFiles(m, k, files); });
            connect(s, &StateSlot::chooseRequested, this, [this, m, k] { chooseFile(m, k); });
            connect(s, &StateSlot::clearRequested, this, [this, m, k] { clearState(m, k); });
            connect(s, &StateSlot::clipFrameRequested, this, [this, m, k] { pickFromClip(m, k); });
            grid_->addWidget(s, row, 1 + k);
        }
        auto* add = new QToolButton(content_);
        add->setObjectName(QString("addState-%1").arg(m));
        add->setText("+");
        add->setToolTip(tr("Add a state to %1").arg(name));
        add->setEnabled(writable);
        connect(add, &QToolButton::clicked, this, [this, m] { addState(m); });
        auto* remove = new QToolButton(content_);
        remove->setObjectName(QString("removeState-%1").arg(m));
        remove->setText("−");
        remove->setToolTip(tr("Remove the last state of %1").arg(name));
        remove->setEnabled(writable && r.states[i] > 1);
        connect(remove, &QToolButton::clicked, this, [this, m] { removeState(m); });
        auto* buttons = new QWidget(content_);
        auto* bl = new QVBoxLayout(buttons);
        bl->setContentsMargins(0, 0, 0, 0);
        bl->addWidget(add);
        bl->addWidget(remove);
        grid_->addWidget(buttons, row, 2 + r.states[i]);
    }
    content_->adjustSize();
}

bool DiscretisationEditor::dropFiles(int muscle, int firstState, const QStringList& files)
{
    if (files.isEmpty() || character_ <= 0)
        return false;
    const std::string region = region_.toStdString();
    const Character& c = document_.character(character_);
    const CharacterRegion& r = regionNamed(c, region);
    // Every file is read and checked before anything changes: one bad file refuses the whole drop.
    std::vector<cv::Mat> art;
    bool needScale = false;
    QStringList odd;
    for (const QString& f : files) {
        try {
            art.push_back(loadArt(f.toStdString(), c.canvas(), svgRasterizer(), QFileInfo(f).fileName().toStdString()));
        } catch (const std::exception& e) {
            prompts_->showError(tr("Cannot use this file as art"), q(e.what()));
            return false;
        }
        if (classifyArt(art.back().size(), c.canvas(), r.placement) == ArtFit::Other) {
            needScale = true;
            odd << tr("%1 (%2x%3)").arg(QFileInfo(f).fileName()).arg(art.back().cols).arg(art.back().rows);
        }
    }
    if (needScale && !prompts_->confirm(tr("Scale the art?"),
                                        tr("%1 is neither the canvas (%2x%3) nor the region (%4x%5). Scale it to the "
                                           "region?")
                                            .arg(odd.join(", "))
                                            .arg(c.canvas().width)
                                            .arg(c.canvas().height)
                                            .arg(r.placement.width)
                                            .arg(r.placement.height)))
        return false;
    std::vector<StateSample> samples;
    try {
        for (int i = 0; i < files.size(); ++i)
            samples.push_back(fileSample(art[std::size_t(i)], c, r, muscle, firstState + i, needScale,
                                         files[i].toStdString()));
    } catch (const std::exception& e) {
        prompts_->showError(tr("Cannot use this file as art"), q(e.what()));
        return false;
    }
    if (samples.size() == 1 && firstState <= r.statesOf(muscle))
        return document_.push(new SetSampleCommand(document_, character_, region, samples.front(),
                                                   tr("Set %1 state %2 from %3")
                                                       .arg(q(document_.faceTemplate().muscles[std::size_t(muscle)].name))
                                                       .arg(firstState)
                                                       .arg(QFileInfo(files.front()).fileName())));
    // Several files: the row's samples with the dropped ones in their places, states added when they run over.
    std::vector<StateSample> row = muscleSamples(r, muscle);
    for (auto& s : samples) {
        const auto at = static_cast<std::size_t>(s.state - 1);
        if (at < row.size())
            row[at] = std::move(s);
        else
            row.push_back(std::move(s));
    }
    return document_.push(new SetMuscleSamplesCommand(document_, character_, region, muscle, std::move(row),
                                                      counted(static_cast<qint64>(files.size()), tr("Fill %2 from %1 file"), tr("Fill %2 from %1 files"))
                                                          .arg(q(document_.faceTemplate().muscles[std::size_t(muscle)].name))));
}

void DiscretisationEditor::chooseFile(int muscle, int state)
{
    const QString file = prompts_->openFile(tr("Art for state %1").arg(state), tr("Art (*.png *.svg)"));
    if (!file.isEmpty())
        dropFiles(muscle, state, {file});
}

void DiscretisationEditor::clearState(int muscle, int state)
{
    const Character& c = document_.character(character_);
    const CharacterRegion& r = regionNamed(c, region_.toStdString());
    document_.push(new SetSampleCommand(document_, character_, r.name, placeholderSample(c, r, muscle, state),
                                        tr("Clear state %1").arg(state)));
}

ClipFramePicker* DiscretisationEditor::pickFromClip(int muscle, int state)
{
    if (!character_ || document_.isReadOnly())
        return nullptr;
    auto* picker = new ClipFramePicker(document_, prompts_, character_, region_, muscle, state, window());
    picker->setAttribute(Qt::WA_DeleteOnClose);
    picker->open();
    return picker;
}

bool DiscretisationEditor::addState(int muscle)
{
    const CharacterRegion& r = regionNamed(document_.character(character_), region_.toStdString());
    return document_.push(new SetMuscleStatesCommand(document_, character_, r.name, muscle, r.statesOf(muscle) + 1));
}

bool DiscretisationEditor::removeState(int muscle)
{
    const CharacterRegion& r = regionNamed(document_.character(character_), region_.toStdString());
    return document_.push(new SetMuscleStatesCommand(document_, character_, r.name, muscle, r.statesOf(muscle) - 1));
}

} // namespace coart::ui
