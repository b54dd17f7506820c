#include "ui/TakePlayer.h"

#include "core/Error.h"
#include "core/analyze/OpenFaceCsv.h"
#include "core/audio/AudioPlayer.h"
#include "core/lipsync/MouthCueEdits.h"
#include "core/pipeline/CharacterVideo.h"
#include "core/pipeline/VoicedCurves.h"
#include "core/render/Compositor.h"
#include "db/ActorModels.h"
#include "db/TakeAudio.h"
#include "db/TakeAudioVoice.h"
#include "ui/ImageConvert.h"
#include "ui/LivePlot.h"
#include "ui/ProgressTask.h"
#include "ui/ProjectDocument.h"
#include "ui/TakeSoundTrack.h"
#include "ui/commands/SetTakeCuesCommand.h"

#include <QChart>
#include <QComboBox>
#include <QDir>
#include <QFileInfo>
#include <QHBoxLayout>
#include <QLabel>
#include <QPushButton>
#include <QSlider>
#include <QSplitter>
#include <QTimer>
#include <QVBoxLayout>

#include <algorithm>
#include <functional>

namespace coart::ui {

namespace {

QString q(const std::string& s) { return QString::fromStdString(s); }

} // namespace

TakePlayer::TakePlayer(ProjectDocument& document, const StudioPrompts* prompts, QWidget* parent)
    : QWidget(parent), document_(document), prompts_(prompts)
{
    buildUi();
    reloadCharacters();
    // A character edited, renamed or removed elsewhere: the list and the picture follow.
    connect(&document_, &ProjectDocument::characterChanged, this, [this](long long id, const QString&) {
        if (id == character_) {
            compositor_.reset();
            revoice(); // its mouth shapes may have changed
            showFrame();
        }
    });
    for (auto signal : {&ProjectDocument::added, &ProjectDocument::removed, &ProjectDocument::renamed})
        connect(&document_, signal, this, [this](db::EntityKind kind, long long) {
            if (kind == db::EntityKind::Character)
                reloadCharacters();
        });
    connect(&document_, &ProjectDocument::removed, this, [this](db::EntityKind kind, long long id) {
        if (kind == db::EntityKind::Take && id == take_)
            setTake(0);
    });
    connect(&document_, &ProjectDocument::renamed, this, [this](db::EntityKind kind, long long id) {
        if (kind == db::EntityKind::Take && id == take_)
            setTake(take_); // the title names it
    });
    connect(&document_, &ProjectDocument::reset, this, [this] {
        reloadCharacters();
        setTake(take_);
    });
    // A cue fixed by hand, or its undo: the track, the picture and the next render follow.
    connect(&document_, &ProjectDocument::takeCuesChanged, this, [this](long long id) {
        if (id != take_)
            return;
        try {
            cues_ = db::TakeAudioStore(document_.project().connection()).cues(take_);
        } catch (const Error& e) {
            fail(tr("Cannot read the mouth cues"), q(e.what()));
        }
        track_->setCues(cues_);
        revoice();
        showFrame();
    });
}

TakePlayer::~TakePlayer() = default;

void TakePlayer::buildUi()
{
    title_ = new QLabel;
    title_->setWordWrap(true);
    characterBox_ = new QComboBox;
    characterBox_->setObjectName("takeCharacter");
    connect(characterBox_, &QComboBox::currentIndexChanged, this, [this] {
        character_ = characterBox_->currentData().toLongLong();
        noneChosen_ = character_ == 0; // (reloadCharacters blocks this signal: only a choice gets here)
        compositor_.reset();
        revoice();
        showFrame();
    });
    blendBox_ = new QComboBox;
    blendBox_->addItem(tr("hard blend"), int(BlendMode::Hard));
    blendBox_->addItem(tr("linear blend"), int(BlendMode::Linear));
    connect(blendBox_, &QComboBox::currentIndexChanged, this,
            [this] { setBlend(BlendMode(blendBox_->currentData().toInt())); });
    auto* render = new QPushButton(tr("Render…"));
    render->setObjectName("renderTake");
    render->setToolTip(tr("Render the character driven by this take to an MP4 or a folder of PNG frames"));
    connect(render, &QPushButton::clicked, this, [this] {
        if (!prompts_ || !prompts_->saveFile)
            return;
        const QString out = prompts_->saveFile(tr("Render Take"), tr("H.264 video (*.mp4);;PNG frames folder (*)"),
                                               q(loaded_.name) + ".mp4");
        if (!out.isEmpty())
            renderTo(out);
    });
    auto* exportButton = new QPushButton(tr("Export Curves…"));
    exportButton->setObjectName("exportCurves");
    exportButton->setToolTip(tr("Write the take's muscle curves as CSV or JSON (the columns of coart analyze)"));
    connect(exportButton, &QPushButton::clicked, this, [this] {
        if (!prompts_ || !prompts_->saveFile || !prompts_->chooseItem)
            return;
        const QString columns = prompts_->chooseItem(tr("Export Curves"), tr("Columns"),
                                                     {tr("coart (one column per muscle)"), tr("OpenFace 2.x (AUxx_r, AUxx_c)")});
        if (columns.isEmpty())
            return;
        const bool openFace = columns.startsWith("OpenFace");
        const QString out = prompts_->saveFile(tr("Export Curves"),
                                               openFace ? tr("CSV (*.csv)") : tr("CSV (*.csv);;JSON (*.json)"),
                                               q(loaded_.name) + ".csv");
        if (!out.isEmpty())
            exportTo(out, openFace);
    });
    auto* top = new QHBoxLayout;
    top->addWidget(title_, 1);
    top->addWidget(characterBox_);
    top->addWidget(blendBox_);
    top->addWidget(render);
    top->addWidget(exportButton);

    view_ = new QLabel(tr("no character"));
    view_->setAlignment(Qt::AlignCenter);
    view_->setMinimumSize(240, 240);
    view_->setSizePolicy(QSizePolicy::Ignored, QSizePolicy::Ignored);
    plot_ = new LivePlot;
    track_ = new TakeSoundTrack;
    track_->setToolTip(tr("The take's sound and its mouth cues: right-click a cue to change its shape, drag the line "
                          "between two cues to move it"));
    connect(track_, &TakeSoundTrack::shapeRequested, this, &TakePlayer::setCueShape);
    connect(track_, &TakeSoundTrack::boundaryRequested, this, &TakePlayer::moveCueBoundary);
    // The track's seconds line up with the plot's.
    connect(plot_->chart(), &QChart::plotAreaChanged, this, [this](const QRectF& area) {
        track_->setMargins(static_cast<int>(area.left()), static_cast<int>(plot_->width() - area.right()));
    });
    auto* split = new QSplitter(Qt::Vertical);
    split->addWidget(view_);
    split->addWidget(plot_);
    split->addWidget(track_);
    split->setStretchFactor(0, 3);
    split->setStretchFactor(1, 2);
    split->setStretchFactor(2, 1);
    soundLabel_ = new QLabel;
    soundLabel_->setObjectName("takeSoundMessage");
    soundLabel_->setWordWrap(true);

    playButton_ = new QPushButton(tr("Play"));
    playButton_->setCheckable(true);
    connect(playButton_, &QPushButton::toggled, this, &TakePlayer::play);
    slider_ = new QSlider(Qt::Horizontal);
    slider_->setRange(0, 0);
    connect(slider_, &QSlider::valueChanged, this, [this](int frame) {
        seek(frame);
        if (isPlaying())
            startClock(); // scrubbing while playing: play on from there, sound too
    });
    frameLabel_ = new QLabel;
    frameLabel_->setMinimumWidth(150);
    auto* transport = new QHBoxLayout;
    transport->addWidget(playButton_);
    transport->addWidget(slider_, 1);
    transport->addWidget(frameLabel_);

    timer_ = new QTimer(this);
    timer_->setTimerType(Qt::PreciseTimer);
    connect(timer_, &QTimer::timeout, this, &TakePlayer::tick);

    auto* layout = new QVBoxLayout(this);
    layout->addLayout(top);
    layout->addWidget(split, 1);
    layout->addWidget(soundLabel_);
    layout->addLayout(transport);
}

void TakePlayer::reloadCharacters()
{
    const long long keep = character_;
    const QSignalBlocker b(characterBox_);
    characterBox_->clear();
    characterBox_->addItem(tr("(no character)"), 0LL);
    for (const auto& c : document_.project().characters().list())
        characterBox_->addItem(q(c.name), c.id);
    // The character shown stays; with none yet (the player is made when the project opens, before any take is
    // chosen) or when it was removed, the first character, as the live preview picks: "(no character)" found by
    // its id 0 would leave a player that shows nothing although the project has characters (issue 27).
    // "(no character)" chosen on purpose stays chosen.
    int index = keep ? characterBox_->findData(keep) : (noneChosen_ ? 0 : -1);
    if (index < 0)
        index = characterBox_->count() > 1 ? 1 : 0;
    characterBox_->setCurrentIndex(std::max(0, index));
    if (characterBox_->currentData().toLongLong() != keep) {
        character_ = characterBox_->currentData().toLongLong();
        compositor_.reset();
        revoice();
    }
    showFrame();
}

void TakePlayer::setTake(long long id)
{
    play(false);
    take_ = 0;
    loaded_ = {};
    try {
        if (id) {
            loaded_ = document_.project().takes().load(id);
            take_ = id;
        }
    } catch (const Error& e) {
        fail(tr("Cannot show the take"), q(e.what()));
    }
    plot_->clear();
    if (take_) {
        const db::TakeInfo info = document_.project().takes().get(take_);
        const db::TakeContext context = db::takeContext(document_.project(), info);
        std::vector<std::string> names;
        for (const MuscleGroup& m : context.faceTemplate.muscles)
            names.push_back(m.name);
        plot_->setMuscles(names);
        plot_->setCurves(db::takeCurves(loaded_));
        readSound();
        title_->setText(tr("<b>%1</b> — %2 frames at %3 fps, %4 s%5")
                            .arg(q(info.name).toHtmlEscaped())
                            .arg(info.frames)
                            .arg(info.fps, 0, 'f', 1)
                            .arg(info.duration, 0, 'f', 2)
                            .arg(sound_ ? tr(", with %1 s of sound and %2 mouth cues")
                                              .arg(sound_->duration(), 0, 'f', 2)
                                              .arg(cues_.size())
                                        : QString()));
    } else {
        readSound();
        title_->setText(tr("no take"));
    }
    revoice();
    const QSignalBlocker b(slider_);
    slider_->setRange(0, std::max(0, frameCount() - 1));
    frame_ = -1;
    seek(0);
}

bool TakePlayer::setCharacter(const QString& name)
{
    const int index = characterBox_->findText(name);
    if (index < 0)
        return false;
    characterBox_->setCurrentIndex(index);
    return true;
}

void TakePlayer::setBlend(BlendMode mode)
{
    blend_ = mode;
    const QSignalBlocker b(blendBox_);
    blendBox_->setCurrentIndex(std::max(0, blendBox_->findData(int(mode))));
    showFrame();
}

void TakePlayer::seek(int frame)
{
    frame = std::clamp(frame, 0, std::max(0, frameCount() - 1));
    if (frame == frame_)
        return;
    frame_ = frame;
    {
        const QSignalBlocker b(slider_);
        slider_->setValue(frame);
    }
    showFrame();
    emit frameShown(frame_);
}

void TakePlayer::readSound()
{
    if (!noOutputSaid_)
        soundLabel_->clear();
    sound_.reset();
    cues_.clear();
    audio_.reset();
    if (take_) {
        try {
            const db::TakeAudioStore audio(document_.project().connection());
            cues_ = audio.cues(take_);
            if (audio.info(take_))
                sound_ = audio.load(take_);
        } catch (const Error& e) {
            // A damaged chunk: said, and the take plays without its sound.
            fail(tr("Cannot play the take's sound"), q(e.what()));
            soundLabel_->setText(tr("The take's sound cannot be read: it plays without it."));
        }
    }
    const double end = loaded_.frames.empty() ? 1.0 : std::max(loaded_.frames.back().time, 1e-3);
    track_->setTrack(sound_, cues_, 0, end);
}

void TakePlayer::revoice()
{
    voiced_ = {};
    if (!take_ || loaded_.frames.empty())
        return;
    voiced_ = db::takeMuscleCurves(loaded_);
    if (cues_.empty() || !character_)
        return;
    try {
        const db::TakeContext context = db::takeContext(document_.project(), document_.project().takes().get(take_));
        voiceTheCurves(document_.character(character_), context.faceTemplate, cues_, voiced_);
    } catch (const Error&) {
        voiced_ = db::takeMuscleCurves(loaded_); // the face's own levels; the view says what is wrong as it composes
    }
}

QString TakePlayer::soundMessage() const { return soundLabel_->text(); }

MouthShape TakePlayer::shownMouth() const
{
    return frame_ >= 0 && static_cast<std::size_t>(frame_) < voiced_.mouth.size()
               ? voiced_.mouth[static_cast<std::size_t>(frame_)]
               : MouthShape::X;
}

void TakePlayer::startClock()
{
    playFrom_ = frame_ >= 0 && frame_ < frameCount() ? loaded_.frames[static_cast<std::size_t>(frame_)].time : 0.0;
    clock_.start();
    if (!sound_)
        return;
    if (!audio_)
        audio_ = std::make_unique<AudioPlayer>(*sound_);
    if (!audio_->play(playFrom_) && !noOutputSaid_) {
        // Said once: the pictures play on the player's own clock.
        noOutputSaid_ = true;
        soundLabel_->setText(tr("No sound: %1. The take plays without it.").arg(q(audio_->problem())));
    }
}

void TakePlayer::tick()
{
    if (frameCount() == 0) {
        playButton_->setChecked(false);
        return;
    }
    // The audio output's clock when it plays, so the picture follows what is heard; else the player's own.
    double t = audio_ && audio_->hasOutput() ? audio_->position() : -1.0;
    if (t < 0)
        t = playFrom_ + static_cast<double>(clock_.nsecsElapsed()) / 1e9;
    const double frame = 1.0 / (loaded_.fps > 0 ? loaded_.fps : 30.0);
    const auto later = std::upper_bound(loaded_.frames.begin(), loaded_.frames.end(), t,
                                        [](double time, const db::TakeFrame& f) { return time < f.time; });
    seek(std::max(0, static_cast<int>(later - loaded_.frames.begin()) - 1));
    if (t >= loaded_.frames.back().time + frame)
        playButton_->setChecked(false); // the end: stop, and the next Play starts over
}

void TakePlayer::play(bool on)
{
    if (on && frameCount() > 1) {
        if (frame_ + 1 >= frameCount())
            seek(0);
        startClock();
        // Twice a frame: the frame shown follows the clock, never drifts from it.
        timer_->start(std::max(5, static_cast<int>(std::lround(500.0 / (loaded_.fps > 0 ? loaded_.fps : 30.0)))));
    } else {
        timer_->stop();
        if (audio_)
            audio_->stop();
    }
    const QSignalBlocker b(playButton_);
    playButton_->setChecked(timer_->isActive());
    playButton_->setText(timer_->isActive() ? tr("Pause") : tr("Play"));
}

bool TakePlayer::isPlaying() const { return timer_->isActive(); }

void TakePlayer::showFrame()
{
    const bool any = frame_ >= 0 && frame_ < frameCount();
    frameLabel_->setText(any ? tr("frame %1 / %2 · %3 s")
                                   .arg(frame_ + 1)
                                   .arg(frameCount())
                                   .arg(loaded_.frames[static_cast<std::size_t>(frame_)].time, 0, 'f', 2)
                             : tr("no frames"));
    if (any) {
        plot_->setMarker(loaded_.frames[static_cast<std::size_t>(frame_)].time);
        track_->setMarker(loaded_.frames[static_cast<std::size_t>(frame_)].time);
    }
    picture_ = {};
    if (!any || !character_) {
        view_->setPixmap({});
        view_->setText(character_ ? tr("no frames") : tr("no character"));
        return;
    }
    try {
        if (!compositor_) {
            characterCopy_ = std::make_unique<Character>(document_.character(character_));
            compositor_ = std::make_unique<Compositor>(*characterCopy_);
        }
        const auto f = static_cast<std::size_t>(frame_);
        const bool voiced = f < voiced_.levels.size() && f < voiced_.mouth.size();
        const std::vector<double>& levels = voiced ? voiced_.levels[f] : loaded_.frames[f].levels;
        const std::optional<MouthShape> mouth = voiced ? std::optional(voiced_.mouth[f]) : std::nullopt;
        picture_ = toQImage(compositor_->compose(characterMix(*characterCopy_, levels, blend_), mouth));
    } catch (const Error& e) {
        // A character that does not match the take's template: say so in the view rather than in a dialog per frame.
        compositor_.reset();
        view_->setPixmap({});
        view_->setText(q(e.what()));
        return;
    }
    view_->setPixmap(QPixmap::fromImage(picture_).scaled(view_->size(), Qt::KeepAspectRatio, Qt::SmoothTransformation));
}

bool TakePlayer::renderTo(const QString& out)
{
    play(false);
    try {
        if (!take_)
            throw Error("no take to render");
        if (!character_)
            throw Error("choose the character the take drives first");
        // The curves shown: with the voice's mouth when the take has cues.
        const MuscleCurves curves = voiced_.levels.empty() ? db::takeMuscleCurves(loaded_) : voiced_;
        const Character character = document_.character(character_);
        CharacterVideoOptions options;
        options.render.blend = blend_;
        if (QFileInfo(out).suffix() == "mp4")
            options.sound = db::takeSoundOnVideoClock(document_.project().connection(), take_, loaded_);
        ProgressTask task(this, tr("Rendering take \"%1\"…").arg(q(loaded_.name)));
        const auto result = task.run([&](const StepProgress& progress) {
            renderCharacterVideo(character, curves, out.toStdString(), options, progress);
        });
        if (result.outcome == ProgressTask::Outcome::Failed)
            throw Error(result.error.toStdString());
        if (result.outcome != ProgressTask::Outcome::Done)
            return false;
        written(tr("Take rendered"), tr("Rendered take \"%1\" (%2 frames%3) with %4 to\n%5")
                                         .arg(q(loaded_.name))
                                         .arg(frameCount())
                                         .arg(options.sound ? tr(", with its sound") : QString())
                                         .arg(q(character.name))
                                         .arg(QDir::toNativeSeparators(QFileInfo(out).absoluteFilePath())),
                out);
        return true;
    } catch (const Error& e) {
        fail(tr("Cannot render the take"), q(e.what()));
        return false;
    }
}

bool TakePlayer::editCues(const QString& failure, const QString& step, const std::function<MouthCueTrack()>& edit)
{
    try {
        if (!take_)
            throw Error("no take to edit");
        return document_.push(new SetTakeCuesCommand(document_, take_, edit(), step));
    } catch (const Error& e) {
        fail(failure, q(e.what()));
        return false;
    }
}

bool TakePlayer::setCueShape(int cue, MouthShape shape)
{
    // A negative cue becomes an index past the end, which withCueShape refuses.
    return editCues(tr("Cannot change the mouth cue"), tr("Mouth cue %1 to %2").arg(cue + 1).arg(QChar(shapeLetter(shape))),
                    [&] { return withCueShape(cues_, static_cast<std::size_t>(cue), shape); });
}

bool TakePlayer::moveCueBoundary(int cue, double seconds)
{
    // No cue shorter than a frame of the take (MouthCueBuilder's rule for every shape but a closure).
    const double frame = 1.0 / (loaded_.fps > 0 ? loaded_.fps : 30.0);
    return editCues(tr("Cannot move the mouth cue"), tr("Move mouth cue %1 to %2 s").arg(cue + 1).arg(seconds, 0, 'f', 2),
                    [&] { return withCueBoundary(cues_, static_cast<std::size_t>(cue), seconds, frame); });
}

bool TakePlayer::exportTo(const QString& out, bool openFace)
{
    try {
        if (!take_)
            throw Error("no take to export");
        const db::TakeContext context = db::takeContext(document_.project(), document_.project().takes().get(take_));
        const std::vector<CurveFrame> frames = db::takeCurves(loaded_);
        if (openFace)
            writeOpenFaceCsvFile(out.toStdString(), context.faceTemplate, frames);
        else
            writeCurvesFile(out.toStdString(), context.faceTemplate, context.entries, frames);
        written(tr("Curves exported"), tr("Wrote the curves of take \"%1\" (%2 frames, %3 columns) to\n%4")
                                           .arg(q(loaded_.name))
                                           .arg(frames.size())
                                           .arg(openFace ? tr("OpenFace") : tr("coart"))
                                           .arg(QDir::toNativeSeparators(QFileInfo(out).absoluteFilePath())),
                out);
        return true;
    } catch (const Error& e) {
        fail(tr("Cannot export the curves"), q(e.what()));
        return false;
    }
}

void TakePlayer::written(const QString& title, const QString& text, const QString& path)
{
    if (prompts_ && prompts_->showWritten)
        prompts_->showWritten(title, text, QFileInfo(path).absoluteFilePath());
}

void TakePlayer::fail(const QString& title, const QString& text)
{
    if (prompts_ && prompts_->showError)
        prompts_->showError(title, text);
}

} // namespace coart::ui
