// coart eval — analyse an input with known truth (the synthetic actor's truth.csv) and print the accuracy as JSON.
#include "app/coart/AnalysisSource.h"
#include "app/coart/Commands.h"
#include "core/Error.h"
#include "core/analyze/BehaviourMetrics.h"
#include "core/analyze/Evaluation.h"
#include "core/analyze/StreamAnalyzer.h"
#include "core/io/FrameSource.h"
#include "core/model/TruthCsv.h"

#include <chrono>
#include <iostream>

namespace coart::cli {

void addEvalCommand(CLI::App& app)
{
    static AnalysisSource src;
    static std::string truthFile;
    auto* cmd = app.add_subcommand("eval", "Analyse an input with ground truth and print the accuracy as one JSON object");
    src.addOptions(cmd);
    cmd->add_option("--truth", truthFile, "truth.csv (coart synth performance writes one)")->required();
    cmd->callback([] {
        const ActorModel model = src.model();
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
        auto source = openFrameSource(src.input);
        const auto start = std::chrono::steady_clock::now();
        const std::vector<CurveFrame> frames = analyzeSource(*source, model, src.streamOptions());
        const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        if (frames.size() != truth.rows.size())
            throw Error(truthFile + ": " + std::to_string(truth.rows.size()) + " rows of truth for " +
                        std::to_string(frames.size()) + " frames of " + src.input);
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
        j["behaviour"] = behaviourToJson(evaluateBehaviour(t, predicted, expected));
        j["fps"] = frames.size() / seconds;
        j["mode"] = src.mode;
        j["level"] = src.level;
        j["found"] = found;
        j["basis"] = basisKindName(model.basis);
        std::cout << j.dump(2) << "\n";
    });
}

} // namespace coart::cli
