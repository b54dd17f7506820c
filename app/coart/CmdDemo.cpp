// coart demo — the main job, end to end: synthesise an actor's training session, train the actor, synthesise a
// performance, analyse it, and drive the bundled hand-drawn character and a video-extracted character with it.
// Every step is a library call; this file only sequences them and reports.
#include "app/coart/CharacterSource.h"
#include "app/coart/Commands.h"
#include "core/Error.h"
#include "core/analyze/CurvePlot.h"
#include "core/analyze/Evaluation.h"
#include "core/analyze/StreamAnalyzer.h"
#include "core/io/DataPaths.h"
#include "core/io/FrameSource.h"
#include "core/io/ImageFile.h"
#include "core/render/Compositor.h"
#include "core/render/FrameWriter.h"
#include "core/render/StateMapping.h"
#include "core/render/VideoCharacter.h"
#include "core/synth/PerformanceGenerator.h"
#include "core/synth/SessionGenerator.h"
#include "core/train/SessionLoader.h"
#include "db/ActorModels.h"
#include "db/CharacterStore.h"
#include "db/Project.h"

#include <opencv2/imgproc.hpp>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <sstream>

namespace coart::cli {

namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

double since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

void step(int n, const std::string& what) { std::cout << "[" << n << "/7] " << what << std::endl; }

// The canonical frames of the training clips with their true levels: the material of a video character. `clipIds`
// are the clips' rows in the project (storedClipIds), which the samples keep as their provenance.
std::vector<CanonicalFrame> canonicalMaterial(const SessionManifest& manifest, const std::vector<TrainingClip>& clips,
                                              const std::vector<long long>& clipIds, const FaceTemplate& t)
{
    std::vector<int> toTemplate;
    for (const auto& m : manifest.muscles)
        toTemplate.push_back(t.muscleIndex(m));
    std::vector<CanonicalFrame> frames;
    for (std::size_t c = 0; c < clips.size(); ++c)
        for (std::size_t f = 0; f < clips[c].canonical.size(); ++f) {
            if (!clips[c].found[f] || f >= manifest.clips[c].levels.size())
                continue;
            CanonicalFrame cf;
            cf.image = clips[c].canonical[f];
            cf.levels.assign(t.muscles.size(), 0.0);
            for (std::size_t m = 0; m < toTemplate.size(); ++m)
                if (toTemplate[m] >= 0)
                    cf.levels[static_cast<std::size_t>(toTemplate[m])] = manifest.clips[c].levels[f][m];
            cf.clip = clipIds[c];
            cf.frame = static_cast<int>(f);
            frames.push_back(std::move(cf));
        }
    return frames;
}

cv::Mat onWhite(const cv::Mat& bgra, cv::Size size) { return flatten(fitInto(bgra, size), cv::Scalar(255, 255, 255)); }

} // namespace

void addDemoCommand(CLI::App& app)
{
    auto* cmd = app.add_subcommand("demo", "Run the main job end to end and write its results to --out");
    // The bundled pip by default, found from the program's install prefix (or the source tree, run from build/),
    // so the demo runs from any folder.
    static std::string out = "demo-out", characterDir = bundledCharacterDir("pip").string();
    static int identity = 3;
    static double seconds = 10;
    cmd->add_option("--out", out, "Output folder")->capture_default_str();
    cmd->add_option("--character", characterDir, "The hand-drawn character's folder")->capture_default_str();
    cmd->add_option("--identity", identity, "Synthetic actor")->capture_default_str();
    cmd->add_option("--seconds", seconds, "Length of the performance")->capture_default_str();
    cmd->callback([] {
        const auto start = Clock::now();
        const fs::path dir = out;
        std::error_code ec;
        fs::create_directories(dir, ec);
        if (ec)
            throw Error(out + ": cannot create output folder (" + ec.message() + ")");
        if (!fs::exists(fs::path(characterDir) / "manifest.json"))
            throw Error("character folder " + characterDir + ": no manifest.json there (pass --character DIR, or " +
                        "reinstall CoArt Studio: its pip is in " + bundledCharacterDir("pip").string() + ")");
        const Character pip = loadCharacterFromFolder(characterDir); // fail early on a broken character

        step(1, "synthesising the training session of actor " + std::to_string(identity));
        SessionOptions so;
        so.identity = identity;
        so.seed = 1;
        so.markers = true;
        const SessionManifest manifest = generateSession(so, dir / "session");

        step(2, "training (markers aligner, DoG lighting, FastICA)");
        fs::remove(dir / "demo.coart", ec);
        db::Project project = db::Project::create(dir / "demo.coart");
        const FaceTemplate t = project.faceTemplate();
        SessionLoadOptions lo;
        lo.aligner = "markers";
        lo.keepCanonical = true;
        const std::vector<TrainingClip> clips = loadSession(manifest, t, lo);
        ActorTrainingOptions to;
        to.normalisation = normalisationOf(lo);
        to.crossValidationFolds = 3;
        const auto trainStart = Clock::now();
        const ActorModel model = trainActor("synth-" + std::to_string(identity), t, clips, to);
        const double trainSeconds = since(trainStart);
        db::storeTrainedActor(project, model.actor, manifest, model);

        std::ostringstream length;
        length << seconds;
        step(3, "synthesising a " + length.str() + " s performance");
        PerformanceOptions po;
        po.identity = identity;
        po.seed = 2;
        po.seconds = seconds;
        po.markers = true;
        const TruthTable truth = generatePerformance(po, dir / "performance");

        step(4, "analysing the performance");
        auto source = openFrameSource((dir / "performance" / "performance.mkv").string());
        std::vector<cv::Mat> inputs;
        const auto analyseStart = Clock::now();
        const std::vector<CurveFrame> frames = analyzeSource(*source, model, {}, [&](const cv::Mat& f, const CurveFrame&) {
            inputs.push_back(f.clone());
            return true;
        });
        const double analyseFps = frames.size() / since(analyseStart);
        writeCurvesFile(dir / "curves.csv", t, entryNames(model), frames);

        std::vector<std::vector<double>> predicted, expected;
        for (std::size_t f = 0; f < frames.size() && f < truth.rows.size(); ++f) {
            predicted.push_back(frames[f].analysis.levels);
            std::vector<double> row(t.muscles.size(), 0.0);
            for (std::size_t m = 0; m < truth.muscles.size(); ++m)
                if (const int i = t.muscleIndex(truth.muscles[m]); i >= 0)
                    row[static_cast<std::size_t>(i)] = truth.rows[f].levels[m];
            expected.push_back(row);
        }
        const EvaluationMetrics metrics = evaluateCurves(t, predicted, expected);
        writeImage((dir / "curves.png").string(), plotCurves(t, predicted, expected, {0, 3, 4, 6, 8, 9, 11, 13, 15}));

        step(5, "building the video-extracted character from the training clips");
        const Character video = extractVideoCharacter("synth-" + std::to_string(identity) + "-video", t,
                                                      canonicalMaterial(manifest, clips,
                                                                        db::storedClipIds(project, model.actor, manifest), t));
        project.characters().save(pip);
        project.characters().save(video);

        step(6, "rendering input | " + pip.name + " | " + video.name + " into demo.mp4");
        const Compositor drawn(pip), extracted(video);
        const cv::Size tile(240, 240);
        FrameWriter writer(dir / "demo.mp4", source->fps() > 0 ? source->fps() : 30.0, {360 + 2 * tile.width, 240});
        for (std::size_t f = 0; f < frames.size(); ++f) {
            const auto& levels = frames[f].analysis.levels;
            cv::Mat in;
            cv::resize(inputs[f], in, {360, 240});
            const cv::Mat a = onWhite(drawn.compose(characterMix(pip, levels, BlendMode::Linear)), tile);
            const cv::Mat b = onWhite(extracted.compose(characterMix(video, levels, BlendMode::Linear)), tile);
            cv::Mat row;
            cv::hconcat(std::vector<cv::Mat>{in, a, b}, row);
            writer.write(row);
            if (f == frames.size() / 2)
                writeImage((dir / "demo-frame.png").string(), row);
        }

        step(7, "done");
        nlohmann::json report = evaluationToJson(t, metrics);
        report["analysis_fps"] = analyseFps;
        report["training_seconds"] = trainSeconds;
        report["cross_validation"] = model.report["summary"];
        report["total_seconds"] = since(start);
        std::ofstream(dir / "demo-report.json") << report.dump(2) << "\n";
        std::cout << std::fixed << std::setprecision(3) << "accuracy on " << metrics.frames
                  << " unseen frames: actuation MAE " << metrics.actuationMae
                  << ", active muscle " << metrics.activeMuscleAccuracy << ", neutral " << metrics.neutralAccuracy
                  << std::setprecision(1) << "\nanalysis " << analyseFps << " fps (align + normalise + 9 regions + smoothing), training "
                  << trainSeconds << " s\nwrote " << out << "/demo.mp4, curves.csv, curves.png, demo-frame.png, "
                  << "demo-report.json, demo.coart (" << since(start) << " s)\n";
    });
}

} // namespace coart::cli
