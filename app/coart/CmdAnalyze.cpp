// coart analyze — muscle curves of a video, an image folder or an image, by a trained actor's model: into a
// curves file (--out), a take of the project (--take) and/or live over OSC (--osc, docs/live-output.md),
// optionally paced in real time.
#include "app/coart/AnalysisSource.h"
#include "app/coart/Commands.h"
#include "app/coart/CurvesOutput.h"
#include "app/coart/VoiceOptions.h"
#include "core/Error.h"
#include "core/analyze/BehaviourMetrics.h"
#include "core/analyze/StreamAnalyzer.h"
#include "core/analyze/VoiceMouth.h"
#include "core/audio/AudioDecoder.h"
#include "core/io/TextFile.h"
#include "core/io/FrameSource.h"
#include "core/live/BlendshapeMappingJson.h"
#include "core/live/FramePacer.h"
#include "core/live/OscSender.h"
#include "db/TakeRecorder.h"

#include <chrono>
#include <cmath>
#include <iostream>
#include <memory>
#include <optional>
#include <sstream>

namespace coart::cli {

namespace {

struct OscOptions {
    std::string address, scheme = "vmc", mapping, prefix = "/coart";
    bool realtime = false;

    void addOptions(CLI::App* cmd)
    {
        cmd->add_option("--osc", address, "Send each frame live over OSC/UDP to HOST:PORT (e.g. 127.0.0.1:39539)");
        cmd->add_option("--osc-scheme", scheme, "vmc (VMC protocol blendshapes) or coart (raw muscles and regions)")
            ->check(CLI::IsMember({"vmc", "coart"}))
            ->capture_default_str();
        cmd->add_option("--osc-mapping", mapping,
                        "Muscle → blendshape mapping JSON for the vmc scheme (default: built in; "
                        "`coart osc-mapping --out FILE` writes it for editing)");
        cmd->add_option("--osc-prefix", prefix, "Address prefix of the coart scheme")->capture_default_str();
        cmd->add_flag("--realtime", realtime, "Pace frames at the input's frame rate (default: as fast as analysed)");
    }

    std::unique_ptr<OscSender> makeSender(const ActorModel& model) const
    {
        if (address.empty())
            return nullptr;
        const FaceTemplate& t = model.faceTemplate;
        OscSenderOptions o;
        o.endpoint = parseOscEndpoint(address);
        o.scheme = oscSchemeFromName(scheme);
        o.prefix = prefix;
        o.entryNames = entryNames(model);
        if (!mapping.empty()) {
            o.mapping = loadBlendshapeMappingFile(mapping, t);
            o.mappingSource = mapping;
        } else {
            o.mapping = defaultBlendshapeMapping(t);
        }
        return std::make_unique<OscSender>(t, std::move(o));
    }
};

// The lips against the lips (issue 28): the opening measured on the landmarks beside the levels, and their r.
void writeOpening(const std::string& file, const FaceTemplate& t, const std::vector<CurveFrame>& frames)
{
    const int lipsLeft = t.muscleIndex("lips-apart-left"), lipsRight = t.muscleIndex("lips-apart-right"),
              jaw = t.muscleIndex("jaw-drop");
    if (lipsLeft < 0 || lipsRight < 0 || jaw < 0)
        throw Error("--opening: the template has no lips-apart-left, lips-apart-right or jaw-drop");
    std::ostringstream csv;
    csv << "frame,opening,lips-apart-left,lips-apart-right,jaw-drop\n";
    for (const CurveFrame& f : frames) {
        const auto level = [&](int m) { return f.analysis.levels[static_cast<std::size_t>(m)]; };
        csv << f.frame << ",";
        if (std::isfinite(f.mouthOpening))
            csv << f.mouthOpening;
        csv << "," << level(lipsLeft) << "," << level(lipsRight) << "," << level(jaw) << "\n";
    }
    writeTextFileAtomic(file, csv.str(), "mouth opening CSV");
    const OpeningAgreement a = lipsAgainstOpening(t, frames);
    std::cout << file << ": lips-apart r " << a.lipsR << ", jaw-drop r " << a.jawR
              << " against the landmarks' inner-lip opening over " << a.frames << " frames\n";
}

// Gives a recorded take its sound as the frames come (db/TakeRecorder::queueAudio): a chunk of a second each time
// the analysis passes its end, so the sound is flushed with the frames it belongs to and an analysis that fails
// mid-stream keeps both up to the same point.
class SoundFeeder {
public:
    explicit SoundFeeder(const AudioClip& sound) : sound_(sound) {}

    /// Queues the whole chunks that end by `time` (s on the video's clock).
    void feedUntil(db::TakeRecorder& recorder, double time)
    {
        const auto chunk = static_cast<std::size_t>(sound_.sampleRate);
        while (next_ + chunk <= sound_.samples.size() &&
               sound_.start + static_cast<double>(next_ + chunk) / sound_.sampleRate <= time)
            queue(recorder, chunk);
    }
    /// Queues the rest.
    void finish(db::TakeRecorder& recorder) { queue(recorder, sound_.samples.size() - next_); }

private:
    void queue(db::TakeRecorder& recorder, std::size_t n)
    {
        if (n == 0)
            return;
        AudioClip part{{}, sound_.sampleRate, sound_.start + static_cast<double>(next_) / sound_.sampleRate, sound_.source};
        part.samples.assign(sound_.samples.begin() + static_cast<std::ptrdiff_t>(next_),
                            sound_.samples.begin() + static_cast<std::ptrdiff_t>(next_ + n));
        recorder.queueAudio(part);
        next_ += n;
    }

    const AudioClip& sound_;
    std::size_t next_ = 0;
};

} // namespace

void addAnalyzeCommand(CLI::App& app)
{
    static AnalysisSource src;
    static OscOptions osc;
    static CurvesOutput curves;
    static std::string take;
    static VoiceOptions voice;
    static std::string audio;
    auto* cmd = app.add_subcommand("analyze", "Analyse a video or image folder into muscle curves (CSV or JSON), "
                                              "a take in the project and/or live over OSC");
    src.addOptions(cmd);
    curves.addOptions(cmd, "curves.csv or curves.json (one of --out, --take, --osc is required)");
    cmd->add_option("--take", take, "Record the analysis as a take of this name in the project, frame by frame "
                                    "(a failure mid-stream keeps the frames so far), with the input's sound (or "
                                    "--audio's) and, with --lipsync, its mouth cues");
    osc.addOptions(cmd);
    static std::string opening;
    cmd->add_option("--opening", opening,
                    "Also write OPENING.csv: per frame the landmarks' inner-lip opening (over the eye distance) beside "
                    "the lips-apart and jaw-drop levels, to check that the lips follow the lips (landmarks aligner)");
    voice.addOptions(cmd, "Add the voice's mouth cue per frame (mouth_cue) and open the lips and jaw with it "
                          "(docs/lipsync.md)");
    cmd->add_option("--audio", audio, "With --lipsync or --take: the sound (default: the input video's own track)");
    cmd->callback([] {
        if (curves.out.empty() && osc.address.empty() && take.empty())
            throw Error("give --out FILE, --osc HOST:PORT or both, and/or --take NAME");
        if (!voice.enabled && take.empty() && !audio.empty())
            throw Error("--audio needs --lipsync or --take");
        if (voice.enabled && curves.out.empty() && take.empty() && osc.address.empty())
            throw Error("--lipsync adds the mouth cues to the curves file, the take or the OSC output: give --out "
                        "FILE, --take NAME or --osc HOST:PORT");
        const auto begin = std::chrono::steady_clock::now(); // the model's decoding and the aligner's start-up count
        const ActorModel model = src.model();
        // Before opening the input, so a bad address or mapping fails at once.
        const std::unique_ptr<OscSender> sender = osc.makeSender(model);
        auto source = openFrameSource(src.input);
        const double fps = source->fps() > 0 ? source->fps() : 30.0;
        const MouthCueTrack cues = voice.enabled ? voice.cues(audio.empty() ? src.input : audio, fps) : MouthCueTrack{};
        // The take keeps the sound at its own rate, up to 48 kHz. A named --audio must be read; an input without
        // sound (an image folder, a silent video) makes a take without it.
        std::optional<AudioClip> sound;
        std::string noSound;
        if (!take.empty()) {
            try {
                sound = decodeAudio(audio.empty() ? src.input : audio, {48000, true});
            } catch (const Error& e) {
                if (!audio.empty())
                    throw;
                noSound = e.what();
            }
        }
        std::optional<SoundFeeder> feeder;
        if (sound)
            feeder.emplace(*sound);
        std::optional<db::Project> project;
        std::unique_ptr<db::TakeRecorder> recorder;
        if (!take.empty()) {
            project = db::Project::open(src.project);
            recorder = std::make_unique<db::TakeRecorder>(*project, take, static_cast<int>(model.faceTemplate.muscles.size()),
                                                          fps,
                                                          db::actorModelId(*project, src.actor));
        }
        FramePacer pacer;
        const auto start = std::chrono::steady_clock::now();
        double firstFrame = -1; // s from the command's start to the first frame's curves
        std::vector<CurveFrame> frames;
        try {
            frames = analyzeSource(*source, model, src.streamOptions(), [&](const cv::Mat&, const CurveFrame& f) {
                if (firstFrame < 0)
                    firstFrame = std::chrono::duration<double>(std::chrono::steady_clock::now() - begin).count();
                if (osc.realtime)
                    pacer.waitUntil(f.time);
                if (recorder && feeder)
                    feeder->feedUntil(*recorder, f.time + 1.0 / fps);
                if (recorder)
                    recorder->append(f); // as it comes: a failure later keeps it
                if (sender && voice.enabled) {
                    // The voice's cue and visemes go out with the frame; the curves get theirs below, all at once.
                    CurveFrame voiced = f;
                    applyMouthCue(model.faceTemplate, cues, fps, voiced);
                    sender->send(voiced);
                } else if (sender) {
                    sender->send(f);
                }
                return true;
            });
        } catch (const Error& e) {
            if (recorder && recorder->frames() == 0 && recorder->id())
                project->takes().remove(recorder->id()); // nothing recorded: no empty take left behind
            if (recorder && recorder->frames() > 0)
                throw Error(std::string(e.what()) + "; take \"" + take + "\" keeps the " +
                            std::to_string(recorder->frames()) + " frames analysed before");
            throw;
        }
        if (recorder && feeder)
            feeder->finish(*recorder);
        if (recorder && voice.enabled)
            recorder->queueCues(cues);
        if (recorder)
            recorder->flush(db::TakeRecorder::Wait::Yes); // a video without frames still leaves its (empty) take
        const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        if (voice.enabled)
            applyMouthCues(model.faceTemplate, cues, fps, frames);
        if (!curves.out.empty())
            curves.write(model.faceTemplate, entryNames(model), frames);
        int found = 0;
        for (const auto& f : frames)
            found += f.analysis.found;
        std::cout << src.input << ": " << frames.size() << " frames (face found in " << found << ") at "
                  << frames.size() / seconds << " fps";
        if (firstFrame >= 0)
            std::cout << ", first frame " << firstFrame << " s after start";
        if (!curves.out.empty())
            std::cout << " → " << curves.out;
        if (recorder) {
            std::cout << " → take \"" << take << "\"";
            if (sound)
                std::cout << " with " << sound->duration() << " s of sound (" << sound->sampleRate << " Hz)";
            else
                std::cout << " without sound (" << noSound << ")";
            if (voice.enabled)
                std::cout << " and " << cues.size() << " mouth cues";
        }
        if (sender)
            std::cout << " → OSC " << osc.scheme << " " << sender->target() << " (" << sender->packetsSent()
                      << " packets)";
        std::cout << "\n";
        if (!opening.empty())
            writeOpening(opening, model.faceTemplate, frames);
    });
}

} // namespace coart::cli
