// coart take — the project's recorded performances (issue 14): list, show, remove, export their curves (the same
// columns and writer as `coart analyze --out`) and render them (the same code as `coart render`). Takes are
// recorded by `coart analyze … --take NAME` and by the studio's live preview.
#include "app/coart/Commands.h"
#include "app/coart/CurvesOutput.h"
#include "app/coart/RenderOutput.h"
#include "app/coart/VoiceOptions.h"
#include "core/Error.h"
#include "core/pipeline/CharacterVideo.h"
#include "core/pipeline/VoicedCurves.h"
#include "db/ActorModels.h"
#include "db/CharacterTransfer.h"
#include "db/Project.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <iostream>

namespace coart::cli {

namespace {

db::TakeInfo findTake(const db::Project& p, const std::string& name)
{
    if (const auto t = p.takes().find(name))
        return *t;
    std::string names;
    for (const auto& t : p.takes().list())
        names += (names.empty() ? "" : ", ") + t.name;
    throw Error(p.path().string() + ": no take \"" + name + "\" (" + (names.empty() ? "the project has none" : "it has " + names) + ")");
}

// "actor/model" of the model that recorded the take, or "" when it had none or the model is gone.
std::string modelLabel(const db::Project& p, long long model)
{
    if (!model)
        return {};
    for (const auto& m : p.models().list())
        if (m.id == model)
            return p.actors().get(m.actor).name + "/" + m.name;
    return {};
}

std::string characterLabel(const db::Project& p, long long character)
{
    for (const auto& c : p.characters().list())
        if (c.id == character)
            return c.name;
    return {};
}

nlohmann::json takeJson(const db::Project& p, const db::TakeInfo& t)
{
    return {{"name", t.name}, {"frames", t.frames}, {"fps", t.fps}, {"duration", t.duration}, {"muscles", t.muscles},
            {"model", modelLabel(p, t.model)}, {"character", characterLabel(p, t.character)},
            {"created_at", t.createdAt}};
}

} // namespace

void addTakeCommand(CLI::App& app)
{
    auto* take = app.add_subcommand("take", "List, show, remove, export or render the project's recorded takes");
    take->require_subcommand(1);
    static std::string project, name;
    static bool asJson = false;
    auto projectAndName = [](CLI::App* cmd) {
        cmd->add_option("PROJECT", project, "The project file (*.coart)")->required();
        cmd->add_option("NAME", name, "The take")->required();
    };

    auto* list = take->add_subcommand("list", "The takes: name, frames, duration, model and character");
    list->add_option("PROJECT", project, "The project file (*.coart)")->required();
    list->add_flag("--json", asJson, "Print JSON");
    list->callback([] {
        const db::Project p = db::Project::open(project, db::Project::Access::ReadOnly);
        nlohmann::json all = nlohmann::json::array();
        for (const auto& t : p.takes().list())
            all.push_back(takeJson(p, t));
        if (asJson) {
            std::cout << all.dump(2) << "\n";
            return;
        }
        std::cout << project << ": " << all.size() << (all.size() == 1 ? " take" : " takes") << "\n";
        for (const auto& t : all)
            std::cout << "  " << t["name"].get<std::string>() << ": " << t["frames"] << " frames, "
                      << t["duration"].get<double>() << " s at " << t["fps"].get<double>() << " fps"
                      << (t["model"] == "" ? "" : ", model " + t["model"].get<std::string>())
                      << (t["character"] == "" ? "" : ", character " + t["character"].get<std::string>()) << "\n";
    });

    auto* show = take->add_subcommand("show", "One take: its facts and each muscle's mean and peak level");
    projectAndName(show);
    show->add_flag("--json", asJson, "Print JSON");
    show->callback([] {
        const db::Project p = db::Project::open(project, db::Project::Access::ReadOnly);
        const db::TakeInfo info = findTake(p, name);
        const db::Take t = p.takes().load(info.id);
        const db::TakeContext context = db::takeContext(p, info);
        nlohmann::json j = takeJson(p, info);
        long long found = 0;
        for (const auto& f : t.frames)
            found += f.found;
        j["found"] = found;
        j["muscle_levels"] = nlohmann::json::array();
        for (int m = 0; m < t.muscles; ++m) {
            double sum = 0, peak = 0;
            for (const auto& f : t.frames) {
                sum += f.levels[static_cast<std::size_t>(m)];
                peak = std::max(peak, f.levels[static_cast<std::size_t>(m)]);
            }
            const auto& muscles = context.faceTemplate.muscles;
            j["muscle_levels"].push_back(
                {{"muscle", static_cast<std::size_t>(m) < muscles.size() ? muscles[static_cast<std::size_t>(m)].name : std::to_string(m)},
                 {"mean", t.frames.empty() ? 0.0 : sum / static_cast<double>(t.frames.size())},
                 {"peak", peak}});
        }
        if (asJson) {
            std::cout << j.dump(2) << "\n";
            return;
        }
        std::cout << info.name << ": " << info.frames << " frames (face found in " << found << "), "
                  << info.duration << " s at " << info.fps << " fps, recorded " << info.createdAt << "\n";
        if (j["model"] != "")
            std::cout << "  model " << j["model"].get<std::string>() << "\n";
        if (j["character"] != "")
            std::cout << "  character " << j["character"].get<std::string>() << "\n";
        for (const auto& m : j["muscle_levels"])
            std::cout << "  " << m["muscle"].get<std::string>() << ": mean " << m["mean"].get<double>() << ", peak "
                      << m["peak"].get<double>() << "\n";
    });

    auto* remove = take->add_subcommand("remove", "Delete a take");
    projectAndName(remove);
    remove->callback([] {
        db::Project p = db::Project::open(project);
        const db::TakeInfo info = findTake(p, name);
        p.takes().remove(info.id);
        std::cout << project << ": removed take \"" << name << "\" (" << info.frames << " frames)\n";
    });

    auto* exportCmd = take->add_subcommand("export", "Write a take's curves as CSV or JSON (the columns of "
                                                     "coart analyze --out)");
    projectAndName(exportCmd);
    static CurvesOutput curves;
    curves.addOptions(exportCmd, "curves.csv or curves.json")->required();
    exportCmd->callback([] {
        const db::Project p = db::Project::open(project, db::Project::Access::ReadOnly);
        const db::TakeInfo info = findTake(p, name);
        const db::TakeContext context = db::takeContext(p, info);
        const std::vector<CurveFrame> frames = db::takeCurves(p.takes().load(info.id));
        curves.write(context.faceTemplate, context.entries, frames);
        std::cout << name << ": " << frames.size() << " frames → " << curves.out << "\n";
    });

    auto* render = take->add_subcommand("render", "Render a character driven by a take to an MP4 or PNG frames "
                                                  "(as coart render)");
    projectAndName(render);
    static std::string character;
    static RenderOutput output;
    static VoiceOptions voice;
    render->add_option("--character", character, "Character NAME in the project")->required();
    output.addOptions(render);
    voice.addOptions(render, "With --audio: the voice drives the character's mouth in time with the sound: its mouth "
                             "shapes' drawings, or else lips-apart and jaw-drop (docs/lipsync.md)");
    render->callback([] {
        if (voice.enabled && output.audio.empty())
            throw Error("--lipsync needs the voice in --audio FILE");
        const db::Project p = db::Project::open(project, db::Project::Access::ReadOnly);
        const db::TakeInfo info = findTake(p, name);
        const db::Take t = p.takes().load(info.id);
        const Character c = db::loadProjectCharacter(p, character);
        MuscleCurves m;
        try {
            m = db::takeMuscleCurves(t);
        } catch (const Error& e) {
            throw Error(project + ": " + e.what());
        }
        if (voice.enabled)
            voiceTheCurves(c, db::takeContext(p, info).faceTemplate, voice.cues(output.audio, m.framesPerSecond()), m);
        const CharacterVideoResult r = renderCharacterVideo(c, m, output.out, output.options());
        std::cout << output.out << ": " << r.frames << " frames of character \"" << c.name << "\" driven by take \""
                  << name << "\", " << r.size.width << "x" << r.size.height << ", " << r.codec << ", blend "
                  << output.blend << (r.audio ? ", sound from " + output.audio : std::string()) << "\n";
    });
}

} // namespace coart::cli
