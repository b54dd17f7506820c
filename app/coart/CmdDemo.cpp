// coart demo — the main job. Until the synthetic actor and the characters land it runs the analysis core end to
// end on generated regions (ICA and PCA) and prints what it did.
#include "app/coart/Commands.h"
#include "core/Error.h"
#include "core/analyze/ToyEvaluation.h"

#include <nlohmann/json.hpp>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <iostream>

namespace coart::cli {

void addDemoCommand(CLI::App& app)
{
    auto* cmd = app.add_subcommand("demo", "Run the main job end to end and write its results to --out");
    static std::string out = "demo-out";
    cmd->add_option("--out", out, "Output folder")->capture_default_str();
    cmd->callback([] {
        std::error_code ec;
        std::filesystem::create_directories(out, ec);
        if (ec)
            throw Error(out + ": cannot create output folder (" + ec.message() + ")");
        nlohmann::json report = nlohmann::json::array();
        for (BasisKind kind : {BasisKind::Ica, BasisKind::Pca}) {
            ToyEvaluationOptions o;
            o.basis.kind = kind;
            const auto start = std::chrono::steady_clock::now();
            const ToyEvaluationResult r = evaluateToyClassifier(o);
            const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
            const double muscleAcc = double(r.heldOutMuscleRight) / r.heldOutActive;
            const double stateAcc = double(r.heldOutStateWithin1) / r.heldOutActive;
            const double neutralAcc = double(r.heldOutNeutral ? r.heldOutNeutralRight : 0) / std::max(1, r.heldOutNeutral);
            std::cout << basisKindName(kind) << ": trained a " << o.width << "x" << o.height << " region of "
                      << o.muscles << " muscles from " << r.report.samples << " samples, k=" << r.report.components
                      << " (explains " << r.report.explained * 100 << "%)"
                      << (kind == BasisKind::Ica ? ", FastICA " + std::to_string(r.report.icaIterations) + " iterations" : "")
                      << "\n     training samples exact " << r.trainingExact << "/" << r.trainingSamples
                      << "; held-out muscle " << muscleAcc * 100 << "%, state within 1 " << stateAcc * 100
                      << "%, neutral " << neutralAcc * 100 << "%, level error " << r.meanLevelError << " (" << ms
                      << " ms)\n";
            report.push_back({{"basis", basisKindName(kind)},
                              {"components", r.report.components},
                              {"training_exact", double(r.trainingExact) / r.trainingSamples},
                              {"muscle_accuracy", muscleAcc},
                              {"state_within_1", stateAcc},
                              {"neutral_accuracy", neutralAcc},
                              {"level_mae", r.meanLevelError}});
        }
        const std::string path = out + "/toy-report.json";
        std::ofstream f(path);
        if (!(f << report.dump(2) << "\n"))
            throw Error(path + ": cannot write");
        std::cout << "wrote " << path << "\n";
    });
}

} // namespace coart::cli
