// coart analyze — muscle curves of a video, an image folder or an image, by a trained actor's model.
#include "app/coart/Commands.h"
#include "core/Error.h"
#include "core/analyze/StreamAnalyzer.h"
#include "core/io/FrameSource.h"
#include "db/ActorModels.h"

#include <chrono>
#include <iostream>

namespace coart::cli {

void addAnalyzeCommand(CLI::App& app)
{
    static std::string project, actor, input, out, mode = "single", dlibModel;
    static bool raw = false;
    auto* cmd = app.add_subcommand("analyze", "Analyse a video or image folder into muscle curves (CSV or JSON)");
    cmd->add_option("PROJECT", project, "Project file (.coart)")->required();
    cmd->add_option("INPUT", input, "Video file, image, or folder of images")->required();
    cmd->add_option("--actor", actor, "Trained actor")->required();
    cmd->add_option("--out", out, "curves.csv or curves.json")->required();
    cmd->add_option("--mode", mode, "single (the paper's rule) or separate (co-articulation separation)")
        ->check(CLI::IsMember({"single", "separate"}))
        ->capture_default_str();
    cmd->add_flag("--raw", raw, "No temporal smoothing");
    cmd->add_option("--dlib-model", dlibModel, "dlib 68-point model file (landmarks aligner)");
    cmd->callback([] {
        const ActorModel model = db::loadActorModel(db::Project::open(project, db::Project::Access::ReadOnly), actor);
        StreamOptions o;
        o.mode = separationModeFromName(mode);
        o.smooth = !raw;
        o.alignment.modelPath = dlibModel;
        auto source = openFrameSource(input);
        const auto start = std::chrono::steady_clock::now();
        const std::vector<CurveFrame> frames = analyzeSource(*source, model, o);
        const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        writeCurvesFile(out, model.faceTemplate, entryNames(model), frames);
        int found = 0;
        for (const auto& f : frames)
            found += f.analysis.found;
        std::cout << input << ": " << frames.size() << " frames (face found in " << found << ") at "
                  << frames.size() / seconds << " fps → " << out << "\n";
    });
}

} // namespace coart::cli
