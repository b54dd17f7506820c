// coart train — train an actor from a session manifest and store the model in the project (paper §5).
#include "app/coart/Commands.h"
#include "core/Error.h"
#include "core/train/GatedEntries.h"
#include "core/train/SessionLoader.h"
#include "db/ActorModels.h"
#include "db/Project.h"

#include <chrono>
#include <iostream>

#include <unistd.h>

namespace coart::cli {

namespace {

struct TrainArgs {
    std::string project, actor, session, basis = "ica", aligner, lighting = "dog", bounded = "manifest";
    std::string markerTransform = "affine", smoothing, refine;
    std::string dlibModel, model = "default";
    bool json = false, compare = false, proposed = false;
    int folds = 5;
};

void printReport(const nlohmann::json& report, const std::vector<ClipLoadReport>& clips, double seconds)
{
    std::cout << "aligned " << clips.size() << " clips:";
    for (const auto& c : clips)
        std::cout << " " << c.clip << " " << c.found << "/" << c.frames;
    std::cout << "\n";
    for (const auto& r : report["regions"]) {
        if (r.value("untrained", false)) {
            std::cout << "  " << r["region"].get<std::string>() << ": untrained (no clip actuates";
            for (const auto& m : r["missing_muscles"])
                std::cout << " " << m.get<std::string>();
            std::cout << "); analysis reports it neutral\n";
            continue;
        }
        std::cout << "  " << r["region"].get<std::string>() << ": " << r["components"] << " components ("
                  << r["basis"].get<std::string>() << ", " << r["samples"] << " samples of " << r["pixels"]
                  << " px)";
        if (r.contains("cross_validation"))
            std::cout << ", held-out accuracy " << r["cross_validation"]["accuracy"].get<double>()
                      << ", actuation MAE " << r["cross_validation"]["actuation_mae"].get<double>();
        std::cout << "\n";
        for (const auto& e : r["entries"])
            std::cout << "      " << e["entry"].get<std::string>() << " from " << e["clip"].get<std::string>()
                      << ": frames [" << e["range"][0] << ", " << e["range"][1] << "]"
                      << (e["automatic"].get<bool>() ? " (detected)" : " (given)") << "\n";
    }
    // Issue 28: which clips showed a region moving on its own (a blink in a smile clip) and what training did.
    for (const auto& i : report.value("incidental_motion", nlohmann::json::array())) {
        std::cout << "  incidental motion: " << i["region"].get<std::string>() << " in clip \""
                  << i["clip"].get<std::string>() << "\", frames " << i["frames"][0] << "-" << i["frames"][1];
        if (i.contains("read_as"))
            for (const auto& [entry, n] : i["read_as"].items())
                std::cout << " (" << n << " read as " << entry << ")";
        std::cout << ": " << i["action"].get<std::string>() << "\n";
    }
    // Issue 28: the lips measured on the landmarks, calibrated for this actor (or why not).
    if (const nlohmann::json o = report.value("mouth_opening", nlohmann::json()); o.contains("not_calibrated")) {
        std::cout << "  mouth opening: not calibrated (" << o["not_calibrated"].get<std::string>()
                  << "); the lips are read by their appearance\n";
    } else if (o.contains("rest")) {
        std::cout << "  mouth opening: rest " << o["rest"].get<double>() << " (noise " << o["noise"].get<double>() << ")";
        for (const auto& m : o["muscles"])
            std::cout << ", " << m["muscle"].get<std::string>() << " full at " << m["full"].get<double>() << " ("
                      << m["clip"].get<std::string>() << ")";
        std::cout << ": these muscles follow the landmarks' inner-lip opening\n";
    }
    for (const auto& [key, s] : report["summary"].items())
        std::cout << key << ": accuracy " << s["accuracy"].get<double>() << ", actuation MAE "
                  << s["actuation_mae"].get<double>() << " over " << s["held_out"] << " held-out frames\n";
    std::cout << "trained in " << seconds << " s\n";
}

/// On stderr, with or without --json: each muscle the neutral gate holds even on its own training frames. A muscle
/// the calibrated mouth opening drives (core/analyze/OpeningFusion.h) is still read, from the landmarks.
void warnBelowGate(const ActorModel& model)
{
    for (const GatedEntry& g : gatedEntries(model))
        std::cerr << "warning: " << g.region << ": " << g.entry << " from clip \"" << g.clip
                  << "\" stays below the region's neutral gate (its strongest frame reaches " << g.peakOverGate
                  << " of it): "
                  << (g.measured ? "its appearance will never report it, the landmarks' mouth opening will\n"
                                 : "analysis will never report it; record a stiller neutral clip or a fuller gesture\n");
}

} // namespace

void addTrainCommand(CLI::App& app)
{
    static TrainArgs a;
    auto* cmd = app.add_subcommand("train", "Train an actor from a session manifest; the model is stored in the project");
    cmd->add_option("PROJECT", a.project, "Project file (.coart)")->required();
    cmd->add_option("--actor", a.actor, "Actor name (created when new)")->required();
    cmd->add_option("--session", a.session, "Session manifest (coart synth session writes one)")->required();
    cmd->add_option("--basis", a.basis, "Signature basis")->check(CLI::IsMember({"ica", "pca"}))->capture_default_str();
    cmd->add_option("--aligner", a.aligner, "landmarks | markers (default: markers when the manifest says the actor "
                                            "wears them, else landmarks)")
        ->check(CLI::IsMember({"landmarks", "markers"}));
    cmd->add_option("--lighting", a.lighting, "Lighting normalisation")
        ->check(CLI::IsMember({"laplacian", "log", "dog", "none"}))
        ->capture_default_str();
    cmd->add_option("--marker-transform", a.markerTransform,
                    "Markers aligner: affine (absorbs a turned head's foreshortening) or similarity")
        ->check(CLI::IsMember({"affine", "similarity"}))
        ->capture_default_str();
    cmd->add_option("--transform-smoothing", a.smoothing,
                    "one-euro or none: filter the aligner's transform over time (default: none with markers, whose "
                    "filter lag is misregistration; one-euro with landmarks, which jitter)")
        ->check(CLI::IsMember({"one-euro", "none"}));
    cmd->add_option("--refine", a.refine,
                    "neutral or none: register every frame onto the session's mean neutral face (default: neutral "
                    "with landmarks, none with markers)")
        ->check(CLI::IsMember({"neutral", "none"}));
    cmd->add_option("--bounded", a.bounded, "Bounded gestures: the manifest's ranges when given, or always detect")
        ->check(CLI::IsMember({"manifest", "auto"}))
        ->capture_default_str();
    cmd->add_option("--folds", a.folds, "Cross-validation folds for the report (0: none)")->capture_default_str();
    cmd->add_flag("--compare-bases", a.compare, "Also cross-validate the other basis (ICA vs PCA)");
    cmd->add_flag("--proposed-regions", a.proposed, "Train on the regions proposed from the actor's own motion");
    cmd->add_option("--model", a.model, "Name of the stored model")->capture_default_str();
    cmd->add_option("--dlib-model", a.dlibModel, "dlib 68-point model file (landmarks aligner)");
    cmd->add_flag("--json", a.json, "Print the training report as JSON");
    cmd->callback([] {
        const auto start = std::chrono::steady_clock::now();
        db::Project project = db::Project::open(a.project);
        const FaceTemplate t = project.faceTemplate();
        const SessionManifest manifest = loadSessionManifest(a.session);

        SessionLoadOptions load;
        load.aligner = !a.aligner.empty() ? a.aligner : (manifest.markers ? "markers" : "landmarks");
        load.alignment.lighting = parseLighting(a.lighting);
        load.alignment.markerTransform = a.markerTransform;
        load.alignment.smooth = parseTransformSmoothing(a.smoothing);
        if (!a.refine.empty())
            load.refine = a.refine == "neutral";
        load.alignment.fps = manifest.clips.empty() ? 30 : manifest.clips.front().fps;
        load.alignment.modelPath = a.dlibModel;
        load.useManifestBounded = a.bounded == "manifest";
        ActorTrainingOptions o;
        o.basis.kind = basisKindFromName(a.basis);
        o.normalisation = normalisationOf(load);
        o.crossValidationFolds = a.folds;
        o.compareBases = a.compare;
        o.useProposedRegions = a.proposed;
        // Progress only on a terminal (one rewritten line), so logs and scripts see just the report or the
        // one-line error.
        const bool show = !a.json && isatty(STDERR_FILENO) != 0;
        auto progress = [show](double f, const std::string& stage) {
            if (show)
                std::cerr << "\r[" << static_cast<int>(f * 100) << "%] " << stage << "                    " << std::flush;
            return true;
        };
        std::vector<ClipLoadReport> clipReport;
        cv::Mat reference;
        const std::vector<TrainingClip> clips = loadSession(manifest, t, load, &clipReport, progress, &reference);
        o.normalisation.reference = reference;
        ActorModel model = trainActor(a.actor, t, clips, o, progress);
        if (show)
            std::cerr << "\r" << std::string(60, ' ') << "\r";
        nlohmann::json clipsJson = nlohmann::json::array();
        for (const auto& c : clipReport)
            clipsJson.push_back({{"clip", c.clip}, {"frames", c.frames}, {"found", c.found}});
        model.report["clips"] = clipsJson;
        model.report["session"] = a.session;
        db::storeTrainedActor(project, a.actor, manifest, model, a.model);
        const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        model.report["seconds"] = seconds;
        if (a.json)
            std::cout << model.report.dump(2) << "\n";
        else
            printReport(model.report, clipReport, seconds);
        warnBelowGate(model);
    });
}

} // namespace coart::cli
