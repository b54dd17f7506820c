#include "ui/ClipFramePicker.h"

#include "core/Error.h"
#include "core/render/CharacterEditing.h"
#include "core/render/MouthShapes.h"
#include "db/VideoExtraction.h"
#include "ui/ImageConvert.h"
#include "ui/ProgressTask.h"
#include "ui/ProjectDocument.h"
#include "ui/StudioPrompts.h"
#include "ui/commands/CharacterCommands.h"
#include "ui/commands/MouthShapeCommand.h"

#include <QComboBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QPainter>
#include <QPushButton>
#include <QSlider>
#include <QVBoxLayout>

namespace coart::ui {

namespace {

QString q(const std::string& s) { return QString::fromStdString(s); }

} // namespace

ClipFramePicker::ClipFramePicker(ProjectDocument& document, const StudioPrompts* prompts, long long character,
                                 const QString& region, int muscle, int state, QWidget* parent)
    : QDialog(parent), document_(document), prompts_(prompts), character_(character), region_(region.toStdString()),
      muscle_(muscle), state_(state)
{
    const FaceTemplate& t = document_.faceTemplate();
    for (const Region& r : t.regions)
        if (r.name == region_)
            templateRegion_ = r;
    const QString muscleName = muscle >= 0 && muscle < static_cast<int>(t.muscles.size())
                                   ? q(t.muscles[static_cast<std::size_t>(muscle)].name)
                                   : QString::number(muscle);
    setWindowTitle(tr("State %1 of %2 from a clip frame").arg(state).arg(muscleName));
    build(tr("Use this frame for state %1").arg(state),
          tr("The frame whose level is nearest %1/n with the other muscles at rest").arg(state));
}

ClipFramePicker::ClipFramePicker(ProjectDocument& document, const StudioPrompts* prompts, long long character,
                                 MouthShape shape, QWidget* parent)
    : QDialog(parent), document_(document), prompts_(prompts), character_(character), shape_(shape)
{
    const QString letter(QChar(shapeLetter(shape)));
    setWindowTitle(tr("Mouth shape %1 from a clip frame").arg(letter));
    build(tr("Use this frame for mouth shape %1").arg(letter),
          tr("The frame whose mouth opening is nearest mouth shape %1's").arg(letter));
}

void ClipFramePicker::build(const QString& useText, const QString& suggestTip)
{
    clipBox_ = new QComboBox;
    clipBox_->setObjectName("clipBox");
    clipBox_->addItem(tr("(choose a clip)"));
    const db::Project& p = document_.project();
    for (const auto& a : p.actors().list()) {
        const auto models = p.models().list(a.id);
        if (models.empty())
            continue;
        for (const auto& s : p.actors().sessions(a.id))
            for (const auto& c : p.clips().list(s.id)) {
                if (c.gesture == "neutral")
                    continue;
                clipBox_->addItem(q(a.name + " / " + c.name + " (" + c.gesture + ")"));
                clipIds_.push_back(c.id);
                models_.push_back(models.front().id);
            }
    }
    connect(clipBox_, &QComboBox::activated, this, [this](int index) {
        if (index > 0)
            chooseClip(clipBox_->itemText(index));
    });
    view_ = new QLabel(tr("choose a clip to scrub its frames"));
    view_->setAlignment(Qt::AlignCenter);
    view_->setMinimumSize(320, 240);
    view_->setFrameShape(QFrame::StyledPanel);
    face_ = new QLabel;
    face_->setAlignment(Qt::AlignCenter);
    face_->setFixedWidth(180);
    info_ = new QLabel;
    slider_ = new QSlider(Qt::Horizontal);
    slider_->setObjectName("frameSlider");
    slider_->setEnabled(false);
    connect(slider_, &QSlider::valueChanged, this, &ClipFramePicker::setFrame);
    suggestButton_ = new QPushButton(tr("Suggest"));
    suggestButton_->setToolTip(suggestTip);
    suggestButton_->setEnabled(false);
    connect(suggestButton_, &QPushButton::clicked, this, &ClipFramePicker::suggest);
    useButton_ = new QPushButton(useText);
    useButton_->setObjectName("useFrame");
    useButton_->setEnabled(false);
    useButton_->setDefault(true);
    connect(useButton_, &QPushButton::clicked, this, &ClipFramePicker::useFrame);
    auto* cancel = new QPushButton(tr("Cancel"));
    connect(cancel, &QPushButton::clicked, this, &QDialog::reject);

    auto* buttons = new QHBoxLayout;
    buttons->addWidget(suggestButton_);
    buttons->addStretch(1);
    buttons->addWidget(cancel);
    buttons->addWidget(useButton_);
    auto* layout = new QVBoxLayout(this);
    layout->addWidget(clipBox_);
    auto* pictures = new QHBoxLayout;
    pictures->addWidget(view_, 1);
    pictures->addWidget(face_);
    layout->addLayout(pictures, 1);
    layout->addWidget(slider_);
    layout->addWidget(info_);
    layout->addLayout(buttons);
    resize(620, 520);
}

QStringList ClipFramePicker::clipLabels() const
{
    QStringList labels;
    for (int i = 1; i < clipBox_->count(); ++i)
        labels << clipBox_->itemText(i);
    return labels;
}

bool ClipFramePicker::chooseClip(const QString& label)
{
    const int index = clipLabels().indexOf(label);
    if (index < 0)
        return false;
    const std::size_t i = static_cast<std::size_t>(index);
    std::vector<CanonicalFrame> frames;
    ProgressTask task(this, tr("Analysing clip %1…").arg(label));
    const auto result = task.run([&](const StepProgress& progress) {
        const ActorModel model = document_.project().models().load(models_[i]);
        frames = db::analyseStoredClip(document_.project(), clipIds_[i], model, progress);
    });
    if (result.outcome != ProgressTask::Outcome::Done) {
        if (result.outcome == ProgressTask::Outcome::Failed)
            fail(tr("Cannot analyse the clip"), result.error);
        return false;
    }
    frames_ = std::move(frames);
    clipName_ = label;
    {
        const QSignalBlocker b(clipBox_);
        clipBox_->setCurrentIndex(index + 1);
    }
    {
        const QSignalBlocker b(slider_);
        slider_->setRange(0, std::max(0, frameCount() - 1));
    }
    slider_->setEnabled(frameCount() > 1);
    suggestButton_->setEnabled(true);
    useButton_->setEnabled(true);
    current_ = -1;
    suggest(); // start where Suggest would: the artist adjusts from there
    return true;
}

void ClipFramePicker::setFrame(int index)
{
    if (frames_.empty())
        return;
    index = std::clamp(index, 0, frameCount() - 1);
    if (index == current_)
        return;
    current_ = index;
    {
        const QSignalBlocker b(slider_);
        slider_->setValue(index);
    }
    showCurrent();
}

int ClipFramePicker::clipFrame() const
{
    return current_ >= 0 ? frames_[static_cast<std::size_t>(current_)].frame : -1;
}

void ClipFramePicker::suggest()
{
    try {
        if (shape_) {
            setFrame(static_cast<int>(suggestMouthFrame(frames_, document_.faceTemplate(), *shape_)));
            return;
        }
        const Character& c = document_.character(character_);
        const int states = regionNamed(c, region_).statesOf(muscle_);
        for (const StateSuggestion& s : suggestStates(frames_, templateRegion_, muscle_, states))
            if (s.state == state_)
                setFrame(static_cast<int>(s.frame));
    } catch (const Error& e) {
        fail(tr("Cannot suggest a frame"), q(e.what()));
    }
}

void ClipFramePicker::showCurrent()
{
    const CanonicalFrame& f = frames_[static_cast<std::size_t>(current_)];
    try {
        const Character& c = document_.character(character_);
        std::vector<const Region*> outlined;
        if (shape_) {
            picture_ = toQImage(mouthFrameDrawing(f, c, document_.faceTemplate()).image);
            for (const Region& r : document_.faceTemplate().regions)
                if (isMouthRegion(r.name))
                    outlined.push_back(&r);
            info_->setText(tr("frame %1 of the clip · mouth opening %2 (mouth shape %3 stands for %4)")
                               .arg(f.frame)
                               .arg(mouthOpening(f, document_.faceTemplate()), 0, 'f', 2)
                               .arg(QChar(shapeLetter(*shape_)))
                               .arg(shapeOpenness(*shape_), 0, 'f', 2));
        } else {
            const CharacterRegion& r = regionNamed(c, region_);
            const int states = r.statesOf(muscle_);
            picture_ = toQImage(frameSample(f, c, r, templateRegion_, muscle_, state_).image);
            outlined.push_back(&templateRegion_);
            const double level =
                muscle_ < static_cast<int>(f.levels.size()) ? f.levels[static_cast<std::size_t>(muscle_)] : 0;
            info_->setText(tr("frame %1 of the clip · level %2 (state %3 of %4 stands for %5)")
                               .arg(f.frame)
                               .arg(level, 0, 'f', 2)
                               .arg(state_)
                               .arg(states)
                               .arg(static_cast<double>(state_) / std::max(1, states), 0, 'f', 2));
        }
        view_->setPixmap(QPixmap::fromImage(picture_).scaled(view_->size(), Qt::KeepAspectRatio, Qt::SmoothTransformation));
        // Where the crop comes from: the frame with the template region's outline (normalised canonical coordinates).
        QImage face = toQImage(f.image);
        QPainter painter(&face);
        painter.setRenderHint(QPainter::Antialiasing);
        painter.setPen(QPen(QColor(40, 200, 90), 1.5));
        for (const Region* r : outlined) {
            QPolygonF outline;
            for (const cv::Point2d& v : r->polygon)
                outline << QPointF(v.x * face.width(), v.y * face.height());
            painter.drawPolygon(outline);
        }
        painter.end();
        face_->setPixmap(QPixmap::fromImage(face).scaledToWidth(face_->width(), Qt::SmoothTransformation));
    } catch (const Error& e) {
        picture_ = {};
        view_->setText(q(e.what()));
    }
}

bool ClipFramePicker::useFrame()
{
    if (current_ < 0)
        return false;
    try {
        const Character& c = document_.character(character_);
        if (shape_) {
            MouthDrawing d = mouthFrameDrawing(frames_[static_cast<std::size_t>(current_)], c, document_.faceTemplate());
            if (!document_.push(new SetMouthShapeCommand(document_, character_, *shape_, std::move(d),
                                                         tr("Mouth shape %1 from %2, frame %3")
                                                             .arg(QChar(shapeLetter(*shape_)))
                                                             .arg(clipName_)
                                                             .arg(clipFrame()))))
                return false;
            accept();
            return true;
        }
        const CharacterRegion& r = regionNamed(c, region_);
        StateSample sample = frameSample(frames_[static_cast<std::size_t>(current_)], c, r, templateRegion_, muscle_, state_);
        if (!document_.push(new SetSampleCommand(document_, character_, region_, std::move(sample),
                                                 tr("State %1 from %2, frame %3").arg(state_).arg(clipName_).arg(clipFrame()))))
            return false;
    } catch (const Error& e) {
        fail(tr("Cannot use the frame"), q(e.what()));
        return false;
    }
    accept();
    return true;
}

void ClipFramePicker::fail(const QString& title, const QString& text)
{
    if (prompts_ && prompts_->showError)
        prompts_->showError(title, text);
}

} // namespace coart::ui
