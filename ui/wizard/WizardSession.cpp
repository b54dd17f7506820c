#include "ui/wizard/WizardSession.h"

#include "core/Error.h"
#include "core/face/Lighting.h"
#include "core/model/SessionBuilder.h"
#include "core/train/SignatureBasis.h"
#include "ui/ProjectDocument.h"
#include "ui/commands/WizardCommands.h"

#include <algorithm>

namespace coart::ui {

namespace fs = std::filesystem;

namespace {

constexpr std::pair<WizardSession::Source, const char*> kSources[] = {
    {WizardSession::Source::Videos, "videos"},
    {WizardSession::Source::LongVideo, "long-video"},
    {WizardSession::Source::ImageFolders, "image-folders"},
    {WizardSession::Source::Camera, "camera"},
    {WizardSession::Source::Stream, "stream"},
};

} // namespace

const char* WizardSession::sourceName(Source s)
{
    for (const auto& [source, name] : kSources)
        if (source == s)
            return name;
    return "videos";
}

WizardSession::WizardSession(ProjectDocument& document) : trainingTemplate(document.faceTemplate()), document_(document)
{
    if (!work_.isValid())
        throw Error("the training wizard cannot create a temporary folder (" + work_.errorString().toStdString() + ")");
}

fs::path WizardSession::workFile(const std::string& name) const
{
    return fs::path(work_.path().toStdString()) / name;
}

const FaceTemplate& WizardSession::faceTemplate() const { return document_.faceTemplate(); }

void WizardSession::resume(const db::WizardSession& stored)
{
    stored_ = stored;
    const nlohmann::json& s = stored.state;
    const std::string source = s.value("source", std::string("videos"));
    for (const auto& [kind, name] : kSources)
        if (source == name)
            this->source = kind;
    longVideo = s.value("long_video", std::string());
    liveSpec = s.value("live", std::string());
    markers = s.value("markers", false);
}

nlohmann::json WizardSession::state() const
{
    return {{"source", sourceName(source)}, {"long_video", longVideo}, {"live", liveSpec}, {"markers", markers}};
}

void WizardSession::saveState()
{
    if (!stored_)
        return;
    // Outside the undo stack on purpose (ui/commands/WizardCommands.h says why it cannot meet an undo).
    stored_->state = state();
    db::setWizardState(document_.writable(), stored_->session, stored_->state);
}

long long WizardSession::storeClip(const std::string& gesture, const fs::path& file)
{
    sessionGestureMuscles(faceTemplate(), gesture); // an unknown gesture is refused before anything is stored
    const VideoInfo info = probeVideo(file);
    // One undoable step; the first clip also begins the session (and the actor), in the same step.
    auto* command = new StoreWizardClipCommand(document_, stored_ ? stored_->session : 0, actor, state(), gesture, file, info);
    if (!document_.push(command))
        throw Error(document_.lastError().toStdString());
    const db::WizardClipStep& step = command->step();
    if (!stored_)
        stored_ = step.session;
    loadedClips_.clear(); // the review must load the session again
    model_.reset();
    return step.clip;
}

std::map<std::string, long long> WizardSession::clips() const
{
    std::map<std::string, long long> out;
    if (stored_)
        for (const db::Clip& c : document_.project().clips().list(stored_->session))
            out[c.gesture] = c.id;
    return out;
}

SessionManifest WizardSession::exportSession(const std::vector<std::string>& gestures)
{
    folder_ = fs::path(work_.path().toStdString()) / ("session-" + std::to_string(++exports_));
    createSession(folder_, actor.empty() ? "actor" : actor, faceTemplate(), markers);
    const db::ClipStore store = document_.project().clips();
    const auto all = clips();
    std::vector<std::string> wanted = gestures;
    if (wanted.empty()) {
        // The neutral clip first, then the template's gestures in template order, then co-articulation ones.
        if (all.count("neutral"))
            wanted.push_back("neutral");
        for (const Gesture& g : faceTemplate().gestures)
            if (all.count(g.name))
                wanted.push_back(g.name);
        for (const auto& [gesture, id] : all)
            if (std::find(wanted.begin(), wanted.end(), gesture) == wanted.end())
                wanted.push_back(gesture);
    }
    loadedClipIds_.clear();
    for (const std::string& gesture : wanted) {
        const auto it = all.find(gesture);
        if (it == all.end())
            throw Error("actor \"" + actor + "\": no clip of the " + gesture + " is stored yet");
        const db::Clip clip = store.get(it->second);
        // Exported beside the folder, so addSessionClip links it in under the gesture's name.
        const fs::path video = fs::path(work_.path().toStdString()) / (gesture + fs::path(clip.sourceFile).extension().string());
        store.exportMedia(clip.id, video);
        std::optional<FrameRange> bounded;
        if (const auto r = store.effectiveRange(clip.id, gesture); r && r->kind == db::GestureRange::Kind::Manual)
            bounded = FrameRange{r->firstFrame, r->peakFrame};
        addSessionClip(folder_, {gesture, video, std::nullopt, bounded}, faceTemplate());
        fs::remove(video); // addSessionClip linked it under its own name
        loadedClipIds_.push_back(clip.id);
    }
    // The whole session is checked as `coart session check` checks it (a neutral clip and a gesture); the clips of
    // one check need not make a trainable session.
    return gestures.empty() ? checkSession(folder_, faceTemplate()).manifest : loadSessionManifest(folder_ / "manifest.json");
}

SessionLoadOptions WizardSession::loadOptions() const
{
    SessionLoadOptions o;
    o.aligner = aligner();
    o.keepCanonical = false;
    return o;
}

GestureCheckResult WizardSession::checkClip(const SessionManifest& session, const std::string& gesture,
                                            const TrainingProgress& progress) const
{
    SessionLoadOptions o = loadOptions();
    o.alignment.fps = session.clips.empty() ? 30 : session.clips.front().fps;
    cv::Mat reference;
    const std::vector<TrainingClip> clips = loadSession(session, faceTemplate(), o, nullptr, progress, &reference);
    if (gesture == "neutral" && !clips.empty()) {
        // The neutral face: only whether it stayed found.
        const TrainingClip& c = clips.front();
        GestureCheckResult r;
        r.frames = static_cast<int>(c.frames.size());
        r.found = c.found.empty() ? r.frames : static_cast<int>(std::count(c.found.begin(), c.found.end(), true));
        if (r.found < GestureCheckOptions{}.minFoundFraction * r.frames) {
            r.faceLost = true;
            r.warning = "the face was found in only " + std::to_string(100 * r.found / std::max(1, r.frames)) +
                        " % of the neutral frames — face the camera in good light and record again?";
        }
        return r;
    }
    const auto neutral = std::find_if(clips.begin(), clips.end(), [](const TrainingClip& c) { return c.gesture == "neutral"; });
    const auto clip = std::find_if(clips.begin(), clips.end(), [&](const TrainingClip& c) { return c.gesture == gesture; });
    if (neutral == clips.end() || clip == clips.end())
        throw Error("the check of the " + gesture + " needs the neutral clip and the " + gesture + " clip");
    return checkGesture(faceTemplate(), *neutral, *clip, gesture);
}

void WizardSession::load(const SessionManifest& session, const TrainingProgress& progress)
{
    SessionLoadOptions o = loadOptions();
    o.alignment.fps = session.clips.empty() ? 30 : session.clips.front().fps;
    o.keepCanonical = true;
    std::vector<ClipLoadReport> report;
    cv::Mat reference;
    std::vector<TrainingClip> clips = loadSession(session, faceTemplate(), o, &report, progress, &reference);
    std::vector<GestureCheckResult> checks(clips.size());
    const auto neutral = std::find_if(clips.begin(), clips.end(), [](const TrainingClip& c) { return c.gesture == "neutral"; });
    if (neutral == clips.end())
        throw Error("actor \"" + actor + "\": the session has no neutral clip (record the neutral face first)");
    cv::Mat1f mean(faceTemplate().canonicalSize, 0.f);
    int n = 0;
    for (std::size_t f = 0; f < neutral->canonical.size(); ++f)
        if (neutral->found.empty() || neutral->found[f]) {
            cv::Mat1f g;
            neutral->canonical[f].convertTo(g, CV_32F);
            mean += g;
            ++n;
        }
    cv::Mat face;
    mean.convertTo(face, CV_8U, 1.0 / std::max(1, n));
    for (std::size_t i = 0; i < clips.size(); ++i) {
        if (clips[i].gesture != "neutral")
            checks[i] = checkGesture(faceTemplate(), *neutral, clips[i], clips[i].gesture);
    }
    loadedClips_ = std::move(clips);
    loadReport_ = std::move(report);
    checks_ = std::move(checks);
    reference_ = reference;
    neutralFace_ = face;
    model_.reset();
}

void WizardSession::setManualRange(std::size_t i, const FrameRange& range)
{
    TrainingClip& clip = loadedClips_.at(i);
    if (!range.valid() || range.last >= static_cast<int>(clip.frames.size()))
        throw Error("clip \"" + clip.name + "\": the range " + std::to_string(range.first) + ":" +
                    std::to_string(range.last) + " is outside its " + std::to_string(clip.frames.size()) + " frames");
    if (!document_.push(new SetClipRangeCommand(
            document_, {loadedClipIds_.at(i), clip.gesture, db::GestureRange::Kind::Manual, range.first, range.last},
            QObject::tr("Set the range of the %1").arg(QString::fromStdString(clip.gesture)))))
        throw Error(document_.lastError().toStdString());
    clip.range = range;
    model_.reset();
}

void WizardSession::train(const TrainingProgress& progress)
{
    if (loadedClips_.empty())
        throw Error("actor \"" + actor + "\": the session is not loaded (review the clips first)");
    SessionLoadOptions o = loadOptions();
    ActorTrainingOptions t = trainingOptions;
    t.normalisation = normalisationOf(o);
    t.normalisation.reference = reference_;
    // A gesture whose check found no motion would stop training (no bounded range to detect): it is trained on
    // the whole clip instead, and the report flags it for redoing.
    std::vector<TrainingClip> session = loadedClips_;
    for (std::size_t i = 0; i < session.size(); ++i)
        if (session[i].gesture != "neutral" && !session[i].range && !checks_[i].bounded)
            session[i].range = FrameRange{0, static_cast<int>(session[i].frames.size()) - 1};
    ActorModel m = trainActor(actor, trainingTemplate, session, t, progress);
    nlohmann::json clips = nlohmann::json::array();
    for (const ClipLoadReport& c : loadReport_)
        clips.push_back({{"clip", c.clip}, {"frames", c.frames}, {"found", c.found}});
    m.report["clips"] = clips;
    m.report["session"] = stored_ ? stored_->name : std::string();
    model_ = std::move(m);
}

long long WizardSession::storeModel()
{
    if (!model_ || !stored_)
        throw Error("actor \"" + actor + "\": nothing trained to store");
    // The trained model as a step on the stack: no older command can be undone over it, and its undo gives back
    // the model it replaced and the session to resume.
    auto* step = new TrainActorCommand(document_, stored_->session, actor, *model_, modelName);
    if (!document_.push(step))
        throw Error(document_.lastError().toStdString());
    modelId_ = step->model();
    stored_->state = nullptr;
    return modelId_;
}

} // namespace coart::ui
