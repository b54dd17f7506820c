#include "ui/MouthShapesPane.h"

#include "core/Error.h"
#include "core/io/DataPaths.h"
#include "core/render/CharacterFolder.h"
#include "core/render/MouthShapes.h"
#include "core/render/SampleArt.h"
#include "core/svg/SvgRasterizer.h"
#include "ui/ClipFramePicker.h"
#include "ui/ImageConvert.h"
#include "ui/ProjectDocument.h"
#include "ui/StateSlot.h"
#include "ui/StudioPrompts.h"
#include "ui/commands/MouthShapeCommand.h"

#include <QFileInfo>
#include <QHBoxLayout>
#include <QLabel>
#include <QScrollArea>
#include <QScrollBar>
#include <QUrl>
#include <QVBoxLayout>

#include <filesystem>

namespace coart::ui {

namespace {

QString q(const std::string& s) { return QString::fromStdString(s); }
QString letter(MouthShape s) { return QString(QChar(shapeLetter(s))); }

// What each shape is for (Rhubarb Lip Sync's README, "Mouth shapes"), for the slots' tooltips.
QString shapeUse(MouthShape s)
{
    switch (s) {
    case MouthShape::A: return QObject::tr("closed: M, B, P");
    case MouthShape::B: return QObject::tr("teeth together, slightly open: most consonants, EE");
    case MouthShape::C: return QObject::tr("open: EH, AE");
    case MouthShape::D: return QObject::tr("wide open: AA");
    case MouthShape::E: return QObject::tr("slightly rounded: AO, ER");
    case MouthShape::F: return QObject::tr("puckered: UW, OW, W");
    case MouthShape::G: return QObject::tr("upper teeth on the lower lip: F, V (optional; else B)");
    case MouthShape::H: return QObject::tr("tongue up: long L (optional; else C)");
    case MouthShape::X: return QObject::tr("rest, silence (optional; in silence the face drives the mouth)");
    }
    return {};
}

// The slot's tooltip: what the shape is for and, for reference, the bundled pip's drawing of it (an artist drawing
// a mouth set for the first time sees what each letter looks like; the slot itself shows what the character has).
QString shapeTooltip(MouthShape s)
{
    QString tip = QObject::tr("<p><b>Mouth shape %1</b> — %2.</p>").arg(letter(s), shapeUse(s).toHtmlEscaped());
    const std::filesystem::path reference = bundledCharacterDir("pip") / "mouth" / (letter(s).toStdString() + ".svg");
    if (std::filesystem::exists(reference))
        tip += QObject::tr("<p><img src=\"%1\" width=\"120\"><br>pip's %2, for reference.</p>")
                   .arg(QUrl::fromLocalFile(QString::fromStdString(reference.string())).toString(), letter(s));
    return tip + QObject::tr("<p>Drop a PNG or SVG here, or click to choose a file.</p>");
}

} // namespace

MouthShapesPane::MouthShapesPane(ProjectDocument& document, const StudioPrompts* prompts, QWidget* parent)
    : QWidget(parent), document_(document), prompts_(prompts), title_(new QLabel(this))
{
    setObjectName("mouthShapesPane");
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    title_->setObjectName("mouthShapesTitle");
    title_->setWordWrap(true);
    layout->addWidget(title_);
    // The nine slots scroll sideways: their row must not widen the editor's column beyond the region's states.
    auto* scroll = new QScrollArea(this);
    scroll->setObjectName("mouthShapesScroll");
    scroll->setFrameShape(QFrame::NoFrame);
    scroll->setVerticalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
    scroll->setWidgetResizable(true);
    scroll->setSizePolicy(QSizePolicy::Ignored, QSizePolicy::Fixed); // its width is the column's, not the strip's
    auto* strip = new QWidget(scroll);
    auto* row = new QHBoxLayout(strip);
    row->setContentsMargins(0, 0, 0, 0);
    row->setSpacing(2);
    for (const MouthShape s : kMouthShapes) {
        // State 1.. so the slot takes drops and clicks; its caption shows the shape's letter.
        auto* slot = new StateSlot(-1, static_cast<int>(s) + 1, strip);
        slot->setObjectName("mouth-" + letter(s));
        slot->setLabel(letter(s), tr("Clear"));
        slot->setToolTip(shapeTooltip(s));
        connect(slot, &StateSlot::filesDropped, this, [this, s](const QStringList& files) { dropFiles(s, files); });
        connect(slot, &StateSlot::chooseRequested, this, [this, s] { chooseFile(s); });
        connect(slot, &StateSlot::clearRequested, this, [this, s] { clear(s); });
        connect(slot, &StateSlot::clipFrameRequested, this, [this, s] { pickFromClip(s); });
        slots_[static_cast<std::size_t>(s)] = slot;
        row->addWidget(slot);
    }
    row->addStretch(1);
    scroll->setWidget(strip);
    scroll->setFixedHeight(strip->sizeHint().height() + scroll->horizontalScrollBar()->sizeHint().height());
    layout->addWidget(scroll);
    connect(&document_, &ProjectDocument::characterChanged, this, [this](long long id, const QString&) {
        if (id == character_)
            refresh();
    });
    refresh();
}

void MouthShapesPane::setCharacter(long long id)
{
    character_ = id;
    refresh();
}

void MouthShapesPane::refresh()
{
    const Character* c = nullptr;
    try {
        if (character_ > 0)
            c = &document_.character(character_);
    } catch (const Error&) {
        c = nullptr; // deleted meanwhile
    }
    setEnabled(c && !document_.isReadOnly());
    if (!c) {
        title_->setText(tr("<b>Mouth shapes</b>"));
        return;
    }
    // An empty slot shows the neutral face under the mouth area it would be drawn over.
    cv::Rect area = c->mouth.area;
    if (area.empty())
        try {
            area = defaultMouthArea(*c).area;
        } catch (const Error&) {
            area = cv::Rect({0, 0}, c->canvas());
        }
    const QImage neutral = toQImage(c->neutral(area));
    for (const MouthShape s : kMouthShapes) {
        const MouthDrawing& d = c->mouth.drawings[static_cast<std::size_t>(s)];
        if (!d.image.empty()) {
            slot(s)->setPicture(toQImage(d.image), d.provenance.kind == SampleProvenance::Kind::Clip
                                                       ? tr("clip #%1 @ %2").arg(d.provenance.clip).arg(d.provenance.frame)
                                                       : QFileInfo(q(d.provenance.file)).fileName());
            continue;
        }
        // The optional shapes say what shows instead (Rhubarb's fallbacks; silence is the face's).
        const MouthShape fallback = MouthShapeSet("ABCDEF").map(s);
        slot(s)->setPicture(neutral, s == MouthShape::X ? tr("→ face")
                                     : fallback != s    ? tr("→ %1").arg(letter(fallback))
                                                        : tr("not drawn"));
    }
    QStringList missing;
    for (const MouthShape s : {MouthShape::A, MouthShape::B, MouthShape::C, MouthShape::D, MouthShape::E, MouthShape::F})
        if (!c->mouth.has(s))
            missing << letter(s);
    title_->setText(missing.isEmpty()
                        ? tr("<b>Mouth shapes</b> — the voice shows these while the performer speaks")
                        : tr("<b>Mouth shapes</b> — draw A–F to make the character talk with them (missing: %1); "
                             "until then the voice opens the mouth regions")
                              .arg(missing.join(", ")));
}

bool MouthShapesPane::dropFiles(MouthShape shape, const QStringList& files)
{
    if (files.isEmpty() || character_ <= 0 || document_.isReadOnly())
        return false;
    const QString file = files.front();
    const QString name = QFileInfo(file).fileName();
    try {
        // The area the drawing is for: the character's, or the default one its first drawing gives it.
        Character c = document_.character(character_);
        ensureMouthArea(c);
        const cv::Mat art = loadArt(file.toStdString(), c.canvas(), svgRasterizer(), name.toStdString());
        const bool scale = classifyArt(art.size(), c.canvas(), c.mouth.area) == ArtFit::Other;
        if (scale && !prompts_->confirm(tr("Scale the art?"),
                                        tr("%1 (%2x%3) is neither the canvas (%4x%5) nor the mouth area (%6x%7). Scale "
                                           "it to the mouth area?")
                                            .arg(name)
                                            .arg(art.cols)
                                            .arg(art.rows)
                                            .arg(c.canvas().width)
                                            .arg(c.canvas().height)
                                            .arg(c.mouth.area.width)
                                            .arg(c.mouth.area.height)))
            return false;
        MouthDrawing d = mouthDrawingFromArt(art, c, c.mouth, scale, file.toStdString());
        return document_.push(new SetMouthShapeCommand(document_, character_, shape, std::move(d),
                                                       tr("Set mouth shape %1 from %2").arg(letter(shape), name)));
    } catch (const std::exception& e) {
        prompts_->showError(tr("Cannot use this file as a mouth shape"), q(e.what()));
        return false;
    }
}

bool MouthShapesPane::clear(MouthShape shape)
{
    if (character_ <= 0 || !document_.character(character_).mouth.has(shape))
        return false;
    return document_.push(
        new SetMouthShapeCommand(document_, character_, shape, {}, tr("Clear mouth shape %1").arg(letter(shape))));
}

ClipFramePicker* MouthShapesPane::pickFromClip(MouthShape shape)
{
    if (character_ <= 0 || document_.isReadOnly())
        return nullptr;
    auto* picker = new ClipFramePicker(document_, prompts_, character_, shape, window());
    picker->setAttribute(Qt::WA_DeleteOnClose);
    picker->open();
    return picker;
}

void MouthShapesPane::chooseFile(MouthShape shape)
{
    const QString file = prompts_->openFile(tr("Art for mouth shape %1").arg(letter(shape)), tr("Art (*.png *.svg)"));
    if (!file.isEmpty())
        dropFiles(shape, {file});
}

} // namespace coart::ui
