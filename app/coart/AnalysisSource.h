#pragma once
// The options `coart analyze`, `eval` (and later `render --actor`) share: a project, a trained actor, an input
// and how to analyse it — parsed once here, turned into the library's StreamOptions and a loaded model.
#include "core/analyze/StreamAnalyzer.h"
#include "db/ActorModels.h"
#include "db/Project.h"

#include <CLI/CLI.hpp>

#include <string>

namespace coart::cli {

struct AnalysisSource {
    std::string project, actor, input, mode = "single", level = "nearest", dlibModel;
    bool raw = false;

    void addOptions(CLI::App* cmd)
    {
        cmd->add_option("PROJECT", project, "Project file (.coart)")->required();
        cmd->add_option("INPUT", input, "Video file, image, or folder of images")->required();
        cmd->add_option("--actor", actor, "Trained actor")->required();
        cmd->add_option("--mode", mode, "single (the paper's rule) or separate (co-articulation separation)")
            ->check(CLI::IsMember({"single", "separate"}))
            ->capture_default_str();
        cmd->add_option("--level", level,
                        "nearest (the training state nearest in signature space) or cosine (the paper's "
                        "max-cosine state, eqs 3-4): how a region's actuation level is read")
            ->check(CLI::IsMember({"nearest", "cosine"}))
            ->capture_default_str();
        cmd->add_flag("--raw", raw, "No temporal smoothing");
        cmd->add_option("--dlib-model", dlibModel, "dlib 68-point model file (landmarks aligner)");
    }

    ActorModel model() const
    {
        return db::loadActorModel(db::Project::open(project, db::Project::Access::ReadOnly), actor);
    }

    StreamOptions streamOptions() const
    {
        StreamOptions o;
        o.mode = separationModeFromName(mode);
        o.level = levelRuleFromName(level);
        o.smooth = !raw;
        o.alignment.modelPath = dlibModel;
        return o;
    }
};

} // namespace coart::cli
