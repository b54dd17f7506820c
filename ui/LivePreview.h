#pragma once
// LivePreview — the studio's live preview (issue 14, DESIGN.md's LivePreview): a face from a camera, a live
// stream or a video, analysed by a trained actor, beside the character it drives, with per-muscle meters, a
// scrolling plot of the last seconds, the tracking state and fps · dropped frames · latency; Record keeps the
// performance as a take of the project.
//
// The engine is core/pipeline/LivePipeline: capture and analysis run on their own threads and hand every result
// to this widget, which keeps two things apart — the pictures show only the newest result (latest frame wins; a
// GUI thread that falls behind skips pictures, never stalls the analysis), while the numbers take every analysed
// frame (the plot, analysedFrames() and a recording get each one, in order). So the meters show exactly what
// `coart analyze` writes for the same video and model, and a recorded take's curves are that analysis.
//
// The project is read through the ProjectDocument. Recording queues every analysed frame and writes the queue as
// soon as the connection is free (db/TakeRecorder, flush without waiting: a worker importing or training over the
// same connection never freezes this window, and a crash keeps every frame written); when it stops and the last
// frames are written, one undoable "Record take" step goes on the document's undo stack
// (ui/commands/EntityCommands.h, AddedEntityCommand), which tells every view that the take is there.
//
// The Voice option (issue 25): the performer's voice drives the character's mouth — its mouth drawings while the
// voice speaks, or the mouth regions opened with the voice for a character without them; the face everywhere else
// and in silence. The sound is the video file's own track (its cues made once, on the video's clock, so they land
// on their frames however the video plays), an audio file played in real time, the microphone or a test tone
// (listened to live by core/pipeline/LiveVoice, its cue latency shown in the readout). OSC/VMC output then carries
// the cue's visemes, and a take recorded with the voice on keeps its sound and cues (core/pipeline/VoiceTake →
// db::TakeRecorder::queueAudio / queueCues): the sound as it comes, with the frames, and the cues when it stops.
//
// A video file is recorded whole: Record plays it again from its first frame, every frame analysed whatever
// "Real time" says, so the take has the file's frames at the file's timestamps (issue 27). A take is data, not a
// screen capture: the take player and Render play it at its own rate however fast it was analysed.
#include "core/pipeline/LivePipeline.h"
#include "core/pipeline/VoiceTake.h"

#include <QImage>
#include <QStringList>
#include <QWidget>

#include <atomic>
#include <deque>
#include <memory>
#include <mutex>
#include <optional>
#include <vector>

class QCheckBox;
class QComboBox;
class QDoubleSpinBox;
class QLabel;
class QLineEdit;
class QProgressBar;
class QPushButton;
class QSlider;
class QSpinBox;
class QTimer;

namespace coart::db {
class TakeRecorder;
}

namespace coart::ui {

class LivePlot;
class ProjectDocument;
struct StudioPrompts;

class LivePreview : public QWidget {
    Q_OBJECT
public:
    /// `prompts` asks which file Browse… opens (null: the studio's own dialogs parented to this window, so the
    /// dialog comes up over the preview and not over the main window, which a window manager would raise with it).
    explicit LivePreview(ProjectDocument& document, QWidget* parent = nullptr, const StudioPrompts* prompts = nullptr);
    ~LivePreview() override;

    // ---- set-up (the controls call these; so do the tests) -------------------------------------------------
    /// A video file or image folder, "gst:PIPELINE" (a GStreamer live stream) or "camera" / "camera:N".
    void setSource(const QString& spec);
    /// A video played at its own frame rate, as a camera would deliver it (frames dropped when analysis lags);
    /// off: every frame analysed, as fast as analysis goes.
    void setRealTime(bool on);
    /// "actor/model" as the model list shows it; false when the project has no such model.
    bool setModel(const QString& label);
    /// One or two characters of the project by name (an empty name: none).
    void setCharacters(const QStringList& names);
    /// The voice that drives the mouth from the next start(): "" (off), "video" (the video file's own sound), "mic",
    /// "test" (a test tone), or an audio file played in real time.
    void setVoice(const QString& spec);
    QString voice() const { return voice_; }
    QStringList modelLabels() const;
    QStringList characterNames() const;

    // ---- running ----------------------------------------------------------------------------------------------
    /// Opens the source and starts analysing. False, with the reason in status() and failed(), when the model,
    /// a character or the source cannot be opened ("no camera: …").
    bool start();
    /// Stops (the frames analysed so far stay in analysedFrames()); a recording in progress is finished.
    void stop();
    bool isRunning() const;

    // ---- live controls, applied from the next frame --------------------------------------------------------------
    void setBlend(BlendMode mode, int crossFadeFrames);
    void setRegionSmoothing(int region, const RegionSmoothing& smoothing);
    /// OSC/VMC output to "HOST:PORT" (the sender of `coart analyze --osc`); false, with the reason, on a bad address.
    bool setOsc(bool on, const QString& hostPort = {});
    void resetTracking();

    // ---- transport, for a video or image folder analysed frame by frame (not a live source) -------------------
    /// Holds before the next frame (also before the first, when set before start()), or plays on.
    void setPaused(bool paused);
    bool isPaused() const { return paused_; }
    /// While paused: one more frame.
    void step();
    /// Continues from `frame` (paused: shows that frame). Refused while recording, since a take's time only runs
    /// forward.
    void seek(int frame);
    /// The source's frame count (0 for a live source: no scrubbing).
    int sourceFrames() const { return sourceFrames_; }

    // ---- takes ----------------------------------------------------------------------------------------------------
    /// Starts recording the frames as they are analysed into a new take `name`, starting the preview when it does
    /// not run; a video file starts again from its first frame (see the header comment). False, with the reason,
    /// when the name is taken, the project is read-only or the preview cannot start.
    bool startRecording(const QString& name);
    /// Ends the recording; once its last frames are written, the take becomes one undoable step and takeRecorded
    /// says so. Returns the take's id when that happened at once, 0 when none was recording or the connection is
    /// busy with another thread (the frames are then written, and the step pushed, as soon as it is free).
    long long stopRecording();
    bool isRecording() const { return recorder_ != nullptr; }
    /// Frames analysed for a take and not yet in the file (the recording's and those of takes being finished).
    std::size_t unwrittenTakeFrames() const;

    // ---- what the window shows --------------------------------------------------------------------------------
    const std::vector<double>& meterLevels() const { return shownLevels_; } ///< of the frame shown
    int shownFrame() const { return shownFrame_; }                          ///< its frame number, -1 before any
    QImage inputImage() const { return input_; }                            ///< with the alignment overlay
    QImage characterImage(int index = 0) const;
    QString readout() const;       ///< fps · dropped · latency
    QString trackingState() const; ///< "found", "holding" or "lost"
    QString status() const;        ///< the last message (an error, the end of the source, a take recorded)
    /// The frames analysed since start(), in order: the last kKeptFrames of them (a performer streams for
    /// hours; a recording's frames are in the project as they come, not here).
    const std::deque<CurveFrame>& analysedFrames() const { return analysed_; }
    /// Ten minutes at 30 fps (a few MB).
    static constexpr std::size_t kKeptFrames = 18000;
    LiveStats stats() const;
    /// The voice's cue latency and cost since start() (nothing when the Voice option was off).
    std::optional<LiveVoiceStats> voiceStats() const;
    /// The voice's cues of its last minute, on its own clock (empty when the Voice option was off).
    MouthCueTrack voiceCues() const { return liveVoice_ ? liveVoice_->cues() : MouthCueTrack{}; }
    LivePlot* plot() const { return plot_; }

signals:
    void frameShown(int frame);
    /// The source ended ("") or failed (its message), and the preview stopped.
    void stopped(const QString& error);
    void takeRecorded(long long id);
    void failed(const QString& title, const QString& text);

private:
    void buildUi();
    /// Fills the model and character lists from the project again, keeping what is chosen.
    void refreshLists();
    /// Adds the project's characters to `box`, each with its name as data and its id (see refreshLists).
    void fillCharacters(QComboBox* box) const;
    void reportFailure(const QString& title, const QString& text);
    /// start(), with a video file read frame by frame even when "Real time" is on (a recording).
    bool startRun(bool everyFrame);
    /// Writes what the takes have queued, if the connection is free (else the timer tries again); a take whose
    /// frames are all written after it stopped becomes its undo step.
    void flushTakes();
    /// The recording ends (its frames may still be queued); the UI says so.
    void endRecording();
    void takeDone(const db::TakeRecorder& take);
    /// Queues the voice's new sound into the recording (and, when `last`, its cues).
    void queueTakeVoice(bool last);
    void updateReadout();
    void onFrame(LiveFrame&& frame);   // worker thread
    void drain();                      // GUI thread: the pending frames into plot, recording and views
    void showFrame(const LiveFrame& frame);
    void finish(const QString& error); // GUI thread, after the pipeline ended by itself
    void applyFilter();
    /// The voice setVoice chose, for the source `spec` at `fps`; null when off. Throws coart::Error ("no
    /// microphone: …", a video without sound, naming it).
    std::shared_ptr<LiveVoice> openVoice(const std::string& spec, double fps) const;
    /// The voice's part of the readout.
    QString voiceReadout(std::optional<MouthShape> cue) const;

    ProjectDocument& document_;
    std::unique_ptr<StudioPrompts> ownPrompts_; // when the caller gave none
    const StudioPrompts* prompts_ = nullptr;
    QString source_;
    bool realTime_ = false;
    long long model_ = 0;
    QStringList characterNames_;
    BlendMode blend_ = BlendMode::Hard;
    int crossFade_ = 0;
    TemporalFilterOptions filter_;
    std::optional<OscSenderOptions> osc_;
    QString voice_;
    std::shared_ptr<LiveVoice> liveVoice_; // of the last start(); kept after stop() for its numbers

    std::vector<std::unique_ptr<Character>> characters_; // copies the pipeline reads on its thread
    std::unique_ptr<ActorModel> loadedModel_;
    std::unique_ptr<LivePipeline> pipeline_;

    std::mutex pendingMutex_; // frames from the worker, not yet shown
    std::vector<CurveFrame> pendingCurves_;
    std::vector<double> pendingVoiceTimes_; // each pending frame's time on the voice's clock
    std::optional<LiveFrame> pendingLatest_;
    std::atomic<bool> posted_{false};

    std::deque<CurveFrame> analysed_; // bounded: kKeptFrames
    int run_ = 0;                     // which start() the pipeline running now came from
    std::unique_ptr<db::TakeRecorder> recorder_;
    std::vector<std::unique_ptr<db::TakeRecorder>> finishing_; // stopped, frames still queued: oldest first
    QTimer* flushTimer_ = nullptr;
    std::optional<double> recordFrom_; // the stream time of the take's first frame
    std::unique_ptr<VoiceTake> voiceTake_; // the voice of the take recording, when the Voice option is on
    double recordedUntil_ = 0;             // the take's time after its last frame
    long long lastTake_ = 0;           // the take takeDone() pushed last
    double sourceFps_ = 0;
    int sourceFrames_ = 0;
    bool paused_ = false;
    std::vector<double> shownLevels_;
    int shownFrame_ = -1;
    QImage input_;
    std::vector<QImage> characterImages_;
    QString readout_, tracking_, status_;

    // widgets
    QLineEdit* sourceEdit_ = nullptr;
    QPushButton* browseButton_ = nullptr;
    QCheckBox* realTimeBox_ = nullptr;
    QComboBox* modelBox_ = nullptr;
    QComboBox* characterBox_[2] = {nullptr, nullptr};
    QComboBox* blendBox_ = nullptr;
    QSpinBox* crossFadeBox_ = nullptr;
    QComboBox* regionBox_ = nullptr;
    QDoubleSpinBox* alphaBox_ = nullptr;
    QSpinBox* switchBox_ = nullptr;
    QCheckBox* oscBox_ = nullptr;
    QLineEdit* oscEdit_ = nullptr;
    QComboBox* voiceBox_ = nullptr;
    QLineEdit* voiceFileEdit_ = nullptr;
    QPushButton* voiceBrowse_ = nullptr;
    QCheckBox* normalisedBox_ = nullptr;
    QPushButton* startButton_ = nullptr;
    QPushButton* pauseButton_ = nullptr;
    QPushButton* stepButton_ = nullptr;
    QSlider* scrub_ = nullptr;
    QPushButton* recordButton_ = nullptr;
    QLineEdit* takeEdit_ = nullptr;
    QLabel* inputView_ = nullptr;
    QLabel* normalisedView_ = nullptr;
    QLabel* characterView_[2] = {nullptr, nullptr};
    std::vector<QProgressBar*> meters_;
    std::vector<QLabel*> meterInfo_;
    LivePlot* plot_ = nullptr;
    QLabel* readoutLabel_ = nullptr;
    QLabel* statusLabel_ = nullptr;
};

} // namespace coart::ui
