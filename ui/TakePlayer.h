#pragma once
// TakePlayer — the studio's view of a recorded take (issue 14), shown in the centre when the project tree selects
// a take: a character animated from the take's stored curves, a slider to scrub and Play to play it at its own
// rate, every muscle's curve over the whole take with a cursor at the frame shown, and the two ways out of the
// studio — Render (MP4 or PNG frames, behind a progress dialog with Cancel: core/pipeline/CharacterVideo, the
// code of `coart take render`) and Export Curves (CSV or JSON, coart or OpenFace columns: the writers of
// `coart take export`, so the file is the one `coart analyze --out` wrote for the same analysis).
//
// The character is composed exactly as the renderer composes a frame (characterMix + Compositor); cross-fades are
// left to Render, since they depend on the frames before, which scrubbing skips.
//
// A take with its sound (issue 25, db/TakeAudio.h) plays it in sync with its frames (core/audio/AudioPlayer): the
// frame shown is the one at the time the output is playing, or, without an audio output (no sound card), at the
// time on the player's own clock, which it then says once under the picture. Under the curves, the waveform and
// the mouth cues (ui/TakeSoundTrack): a cue's context menu changes its shape and a boundary can be dragged, each
// an undoable step (ui/commands/SetTakeCuesCommand). With cues, the voice drives the mouth in the picture and in
// Render… (core/pipeline/VoicedCurves), and Render… writes the sound into the MP4.
#include "core/audio/AudioClip.h"
#include "core/lipsync/MouthCue.h"
#include "core/render/Character.h"
#include "core/render/CurvesCsv.h"
#include "core/render/StateMapping.h"
#include "db/TakeStore.h"
#include "ui/StudioPrompts.h"

#include <QElapsedTimer>
#include <QImage>
#include <QWidget>

#include <functional>
#include <memory>
#include <optional>

class QComboBox;
class QLabel;
class QPushButton;
class QSlider;
class QTimer;

namespace coart {
class AudioPlayer;
class Compositor;
} // namespace coart

namespace coart::ui {

class LivePlot;
class ProjectDocument;
class TakeSoundTrack;

class TakePlayer : public QWidget {
    Q_OBJECT
public:
    TakePlayer(ProjectDocument& document, const StudioPrompts* prompts, QWidget* parent = nullptr);
    ~TakePlayer() override;

    /// Shows take `id` (0: none) from its first frame.
    void setTake(long long id);
    long long take() const { return take_; }
    /// The character the take drives, by name; false when the project has none of that name.
    bool setCharacter(const QString& name);
    void setBlend(BlendMode mode);

    int frameCount() const { return static_cast<int>(loaded_.frames.size()); }
    /// Shows frame `frame` (clamped): the slider, the character and the plot's cursor follow.
    void seek(int frame);
    int currentFrame() const { return frame_; }
    void play(bool on);
    bool isPlaying() const;
    /// The character as shown at the current frame (canvas size), or null with no character.
    QImage characterImage() const { return picture_; }
    LivePlot* plot() const { return plot_; }
    TakeSoundTrack* soundTrack() const { return track_; }
    /// The take's sound as stored, if it has one.
    const std::optional<AudioClip>& sound() const { return sound_; }
    /// What the player says about its sound ("" while there is nothing to say): no audio output, a damaged chunk.
    QString soundMessage() const;
    /// The mouth shape the picture shows at the current frame (X with no cues).
    MouthShape shownMouth() const;

    /// Give cue `cue` another shape / move the boundary before it, as the cue track's menu and drag do: one
    /// undoable step each; false (and the reason through the prompts) when refused.
    bool setCueShape(int cue, MouthShape shape);
    bool moveCueBoundary(int cue, double seconds);

    /// Renders the take with the current character and blend to `out` (.mp4 or a folder), behind a progress
    /// dialog; false (and the reason through the prompts) on failure or cancel, the output left as it was. Done,
    /// the prompts say where it went and offer to open it.
    bool renderTo(const QString& out);
    /// Writes the take's curves to `out` (.csv or .json); `openFace` writes OpenFace 2.x columns (CSV only). Done,
    /// the prompts say where it went.
    bool exportTo(const QString& out, bool openFace);

signals:
    void frameShown(int frame);

private:
    void buildUi();
    void reloadCharacters();
    void showFrame();
    /// The frame on the playing clock (the audio output's, else the player's own); stops at the end.
    void tick();
    void startClock();
    /// The curves shown and rendered: the take's levels, with the voice's mouth per frame when it has cues.
    void revoice();
    void readSound();
    /// Pushes the cues `edit` makes as one undoable step named `step`; a refusal is said under `failure`.
    bool editCues(const QString& failure, const QString& step, const std::function<MouthCueTrack()>& edit);
    void fail(const QString& title, const QString& text);
    /// Says what was written where (StudioPrompts::showWritten: Open, Show in Folder).
    void written(const QString& title, const QString& text, const QString& path);

    ProjectDocument& document_;
    const StudioPrompts* prompts_;
    long long take_ = 0;
    db::Take loaded_;
    long long character_ = 0;
    bool noneChosen_ = false; ///< the user chose "(no character)": a reload keeps it
    BlendMode blend_ = BlendMode::Hard;
    std::unique_ptr<Character> characterCopy_; // the compositor keeps a reference: a copy the document cannot replace
    std::unique_ptr<Compositor> compositor_;
    int frame_ = 0;
    QImage picture_;

    QLabel* title_ = nullptr;
    QComboBox* characterBox_ = nullptr;
    QComboBox* blendBox_ = nullptr;
    QLabel* view_ = nullptr;
    QSlider* slider_ = nullptr;
    QPushButton* playButton_ = nullptr;
    QLabel* frameLabel_ = nullptr;
    LivePlot* plot_ = nullptr;
    QTimer* timer_ = nullptr;

    std::optional<AudioClip> sound_;
    MouthCueTrack cues_;
    MuscleCurves voiced_; // the curves with the cue per frame (mouth empty: no cues)
    std::unique_ptr<AudioPlayer> audio_;
    QElapsedTimer clock_;  // the player's own clock, when no audio output plays
    double playFrom_ = 0;  // s on the take's clock where Play started
    bool noOutputSaid_ = false;
    TakeSoundTrack* track_ = nullptr;
    QLabel* soundLabel_ = nullptr;
};

} // namespace coart::ui
