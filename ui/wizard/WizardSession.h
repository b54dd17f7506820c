#pragma once
// WizardSession — what the training wizard (ui/wizard/TrainingWizard.h) has gathered and stored so far, apart
// from its widgets: the actor, the source, the clips stored in the project as they were recorded or marked, the
// session loaded for review (every clip aligned and normalised), the regions chosen and the trained model.
//
// Every step that changes the project is one db/ call (one transaction) and, but for the wizard state, one step on
// the document's undo stack (ui/commands/WizardCommands.h): a clip stored (the first one also creating the actor
// and the session), a range dragged on the review, the model stored with the state cleared
// (db::finishWizardSession, then AddedEntityCommand). The wizard state (for resume) is saved outside the stack. Training and review read only
// what is stored: the clips are exported into a session folder built by core/model/SessionBuilder — the same code
// as `coart session` — and loaded by loadSession, as `coart train` loads it.
#include "core/model/ActorModel.h"
#include "core/train/GestureCheck.h"
#include "core/train/SessionLoader.h"
#include "db/WizardSessions.h"

#include <QString>
#include <QTemporaryDir>

#include <map>
#include <optional>
#include <string>
#include <vector>

namespace coart::ui {

class ProjectDocument;

class WizardSession {
public:
    enum class Source { Videos, LongVideo, ImageFolders, Camera, Stream };
    static const char* sourceName(Source s);

    explicit WizardSession(ProjectDocument& document);

    ProjectDocument& document() const { return document_; }
    const FaceTemplate& faceTemplate() const;
    /// A file in the wizard's temporary folder (recordings and cut clips before they are stored).
    std::filesystem::path workFile(const std::string& name) const;

    // --- Actor and source (kept in the wizard state, for resume)
    std::string actor;
    Source source = Source::Videos;
    std::string longVideo;   ///< LongVideo: the video every gesture is marked in
    std::string liveSpec;    ///< Camera / Stream: what openLiveSource opens ("camera", "gst:…")
    bool markers = false;    ///< the actor wears the head-frame markers: align with them, else dlib landmarks
    std::string aligner() const { return markers ? "markers" : "landmarks"; }

    /// Takes over the actor's unfinished wizard session (its state and clips).
    void resume(const db::WizardSession& stored);
    bool started() const { return stored_.has_value(); }
    long long sessionId() const { return stored_ ? stored_->session : 0; }
    /// Saves the wizard state when the session exists (it is created with the first clip).
    void saveState();
    /// The wizard state as saveState() stores it (the source and its settings, for resume).
    nlohmann::json state() const;

    /// Stores `file` as the clip of `gesture` ("neutral", a template gesture or a co-articulation gesture "a+b"),
    /// replacing the one it had; creates the actor and session first when needed. Throws coart::Error.
    long long storeClip(const std::string& gesture, const std::filesystem::path& file);
    /// The stored clips: gesture → clip id.
    std::map<std::string, long long> clips() const;
    bool hasClip(const std::string& gesture) const { return clips().count(gesture) > 0; }

    /// Exports the stored clips of `gestures` (every stored clip when empty) into a fresh session folder built
    /// with SessionBuilder (GUI thread: it reads the project); returns its manifest.
    SessionManifest exportSession(const std::vector<std::string>& gestures = {});

    /// Aligns the neutral clip and the clip of `gesture` of `session` (exportSession({"neutral", gesture})) and
    /// checks it (face found, expected regions moved). For a worker thread: touches neither widgets nor the
    /// project. Throws coart::Error ("training cancelled" when `progress` says stop).
    GestureCheckResult checkClip(const SessionManifest& session, const std::string& gesture,
                                 const TrainingProgress& progress = {}) const;

    // --- Review: the whole session (exportSession()) loaded on a worker thread, then a range per clip
    void load(const SessionManifest& session, const TrainingProgress& progress = {});
    bool loaded() const { return !loadedClips_.empty(); }
    const std::vector<TrainingClip>& loadedClips() const { return loadedClips_; }
    const std::vector<ClipLoadReport>& loadReport() const { return loadReport_; }
    /// Per loaded clip (same order; the neutral clip's is empty): the check on the whole session's alignment.
    const std::vector<GestureCheckResult>& checks() const { return checks_; }
    /// The bounded range training uses for loaded clip `i`: the one dragged on the review (stored as the clip's
    /// manual range), else none (training detects it per region, as `coart train` does).
    void setManualRange(std::size_t i, const FrameRange& range);
    std::optional<FrameRange> manualRange(std::size_t i) const { return loadedClips_.at(i).range; }
    /// The mean canonical neutral face (8-bit), for the regions page.
    const cv::Mat& neutralFace() const { return neutralFace_; }
    /// The session folder exportSession() built last (manifest.json and the videos): `coart train` takes it.
    std::filesystem::path sessionFolder() const { return folder_; }

    // --- Regions and training
    FaceTemplate trainingTemplate; ///< what Regions chose (the project's template until then)
    ActorTrainingOptions trainingOptions;
    std::string modelName = "default";
    /// Trains on the loaded clips (worker thread); the model is kept here, not stored.
    void train(const TrainingProgress& progress = {});
    /// Stores the trained model and finishes the session (one transaction). Returns the model id.
    long long storeModel();
    const std::optional<ActorModel>& model() const { return model_; }
    long long modelId() const { return modelId_; }

private:
    SessionLoadOptions loadOptions() const;

    ProjectDocument& document_;
    std::optional<db::WizardSession> stored_;
    QTemporaryDir work_;
    std::filesystem::path folder_;
    int exports_ = 0;
    std::vector<TrainingClip> loadedClips_;
    std::vector<ClipLoadReport> loadReport_;
    std::vector<GestureCheckResult> checks_;
    std::vector<long long> loadedClipIds_;
    cv::Mat reference_, neutralFace_;
    std::optional<ActorModel> model_;
    long long modelId_ = 0;
};

} // namespace coart::ui
