// coart eval — analyse an input with known truth (the synthetic actor's truth.csv) and print the accuracy as JSON.
#include "app/coart/Commands.h"
#include "core/Error.h"
#include "core/analyze/Evaluation.h"
#include "core/analyze/StreamAnalyzer.h"
#include "core/io/FrameSource.h"
#include "core/model/TruthCsv.h"
#include "db/ActorModels.h"

#include <chrono>
#include <iostream>

namespace coart::cli {

void addEvalCommand(CLI::App& app)
{
    static std::string project, actor, input, truthFile, mode = "single", dlibModel;
    static bool raw = false;
    auto* cmd = app.add_subcommand("eval", "Analyse an input with ground truth and print the accuracy as one JSON object");
    cmd->add_option("PROJECT", project, "Project file (.coart)")->required();
    cmd->add_option("INPUT", input, "Video file, image, or folder of images")->required();
    cmd->add_option("--actor", actor, "Trained actor")->required();
    cmd->add_option("--truth", truthFile, "truth.csv (coart synth performance writes one)")->required();
    cmd->add_option("--mode", mode, "single or separate")->check(CLI::IsMember({"single", "separate"}))->capture_default_str();
    cmd->add_flag("--raw", raw, "No temporal smoothing");
    cmd->add_option("--dlib-model", dlibModel, "dlib 68-point model file (landmarks aligner)");
    cmd->callback([] {
        const ActorModel model = db::loadActorModel(db::Project::open(project, db::Project::Access::ReadOnly), actor);
        const FaceTemplate& t = model.faceTemplate;
        const TruthTable truth = loadTruthCsv(truthFile);
        // Truth columns by muscle name, in the template's order.
        std::vector<int> column;
        for (const auto& m : t.muscles) {
            const auto it = std::find(truth.muscles.begin(), truth.muscles.end(), m.name);
            if (it == truth.muscles.end())
                throw Error(truthFile + ": no column for muscle \"" + m.name + "\"");
            column.push_back(static_cast<int>(it - truth.muscles.begin()));
        }
        StreamOptions o;
        o.mode = separationModeFromName(mode);
        o.smooth = !raw;
        o.alignment.modelPath = dlibModel;
        auto source = openFrameSource(input);
        const auto start = std::chrono::steady_clock::now();
        const std::vector<CurveFrame> frames = analyzeSource(*source, model, o);
        const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        if (frames.size() != truth.rows.size())
            throw Error(truthFile + ": " + std::to_string(truth.rows.size()) + " rows of truth for " +
                        std::to_string(frames.size()) + " frames of " + input);
        std::vector<std::vector<double>> predicted, expected;
        int found = 0;
        for (std::size_t f = 0; f < frames.size(); ++f) {
            predicted.push_back(frames[f].analysis.levels);
            std::vector<double> row;
            for (int c : column)
                row.push_back(truth.rows[f].levels[static_cast<std::size_t>(c)]);
            expected.push_back(row);
            found += frames[f].analysis.found;
        }
        nlohmann::json j = evaluationToJson(t, evaluateCurves(t, predicted, expected));
        j["fps"] = frames.size() / seconds;
        j["mode"] = mode;
        j["found"] = found;
        j["basis"] = basisKindName(model.basis);
        std::cout << j.dump(2) << "\n";
    });
}

} // namespace coart::cli
