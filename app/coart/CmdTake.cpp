// coart take — the project's recorded performances (issue 14): list, show, remove, export their curves (the same
// columns and writer as `coart analyze --out`) and render them (the same code as `coart render`). Takes are
// recorded by `coart analyze … --take NAME` and by the studio's live preview, with their sound and mouth cues when
// they have them (db/TakeAudio.h): a render carries the take's sound, an export can write it and the cues.
#include "app/coart/Commands.h"
#include "app/coart/CurvesOutput.h"
#include "app/coart/RenderOutput.h"
#include "app/coart/VoiceOptions.h"
#include "core/Error.h"
#include "core/audio/AudioFileWriter.h"
#include "core/lipsync/MouthCueFile.h"
#include "core/pipeline/CharacterVideo.h"
#include "core/pipeline/VoicedCurves.h"
#include "db/ActorModels.h"
#include "db/CharacterTransfer.h"
#include "db/Project.h"
#include "db/TakeAudio.h"
#include "db/TakeAudioVoice.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <filesystem>
#include <iostream>
#include <optional>
#include <sstream>

namespace coart::cli {

namespace {

namespace fs = std::filesystem;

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

// The take's sound (null when it has none) and cue count; a file older than schema 8 has neither.
nlohmann::json audioJson(const db::Project& p, long long take)
{
    if (p.schemaVersion() < 8)
        return nullptr;
    const auto a = db::TakeAudioStore(p.connection()).info(take);
    if (!a)
        return nullptr;
    return {{"duration", a->duration()}, {"sample_rate", a->sampleRate}, {"codec", a->codec}, {"start", a->start},
            {"chunks", a->chunks}, {"bytes", a->bytes}};
}

long long cueCount(const db::Project& p, long long take)
{
    return p.schemaVersion() < 8 ? 0 : db::TakeAudioStore(p.connection()).cueCount(take);
}

nlohmann::json takeJson(const db::Project& p, const db::TakeInfo& t)
{
    return {{"name", t.name}, {"frames", t.frames}, {"fps", t.fps}, {"duration", t.duration}, {"muscles", t.muscles},
            {"model", modelLabel(p, t.model)}, {"character", characterLabel(p, t.character)},
            {"created_at", t.createdAt}, {"audio", audioJson(p, t.id)}, {"mouth_cues", cueCount(p, t.id)}};
}

// " with 4.2 s of sound (48000 Hz flac), 37 mouth cues" or "".
std::string soundText(const nlohmann::json& take)
{
    std::string s;
    if (!take["audio"].is_null()) {
        const auto& a = take["audio"];
        std::ostringstream o;
        o << ", " << a["duration"].get<double>() << " s of sound (" << a["sample_rate"].get<int>() << " Hz "
          << a["codec"].get<std::string>() << ")";
        s += o.str();
    }
    if (take["mouth_cues"].get<long long>() > 0)
        s += ", " + std::to_string(take["mouth_cues"].get<long long>()) + " mouth cues";
    return s;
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
                      << (t["character"] == "" ? "" : ", character " + t["character"].get<std::string>())
                      << soundText(t) << "\n";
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
                  << info.duration << " s at " << info.fps << " fps, recorded " << info.createdAt << soundText(j)
                  << "\n";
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
                                                     "coart analyze --out), its mouth cues and/or its sound");
    projectAndName(exportCmd);
    static CurvesOutput curves;
    static std::string cuesOut, audioOut;
    curves.addOptions(exportCmd, "curves.csv or curves.json");
    exportCmd->add_option("--cues", cuesOut, "Write the take's mouth cues as Rhubarb Lip Sync's JSON or TSV "
                                             "(CUES.json|CUES.tsv; docs/lipsync.md)");
    exportCmd->add_option("--audio", audioOut, "Write the take's sound (SOUND.wav or SOUND.flac), from its first "
                                               "stored sample");
    exportCmd->callback([] {
        if (curves.out.empty() && cuesOut.empty() && audioOut.empty())
            throw Error("give --out FILE, --cues FILE and/or --audio FILE");
        const db::Project p = db::Project::open(project, db::Project::Access::ReadOnly);
        const db::TakeInfo info = findTake(p, name);
        const bool voiced = p.schemaVersion() >= 8;
        // Everything is read and checked before the first file is written.
        const db::TakeAudioStore audio(p.connection());
        const auto sound = voiced ? audio.info(info.id) : std::nullopt;
        if (!audioOut.empty() && !sound)
            throw Error(project + ": take \"" + name + "\" has no sound to write to " + audioOut);
        const MouthCueTrack cues = voiced ? audio.cues(info.id) : MouthCueTrack{};
        if (!cuesOut.empty()) {
            mouthCueFormat(cuesOut);
            if (cues.empty())
                throw Error(project + ": take \"" + name + "\" has no mouth cues to write to " + cuesOut +
                            " (coart analyze --take with --lipsync stores them)");
        }
        const std::optional<AudioClip> clip = audioOut.empty() ? std::nullopt : std::optional<AudioClip>(audio.load(info.id));
        if (!curves.out.empty()) {
            const db::TakeContext context = db::takeContext(p, info);
            const std::vector<CurveFrame> frames = db::takeCurves(p.takes().load(info.id));
            curves.write(context.faceTemplate, context.entries, frames);
            std::cout << name << ": " << frames.size() << " frames → " << curves.out << "\n";
        }
        if (!cuesOut.empty()) {
            writeMouthCueFile(cuesOut, cues, {"take " + name, std::max(info.duration, cues.back().end)});
            std::cout << name << ": " << cues.size() << " mouth cues → " << cuesOut << "\n";
        }
        if (clip) {
            writeAudioFile(audioOut, *clip);
            std::cout << name << ": " << clip->duration() << " s of sound at " << clip->sampleRate << " Hz (from "
                      << clip->start << " s on the take's clock) → " << audioOut << "\n";
        }
    });

    auto* render = take->add_subcommand("render", "Render a character driven by a take to an MP4 or PNG frames "
                                                  "(as coart render)");
    projectAndName(render);
    static std::string character;
    static RenderOutput output;
    static VoiceOptions voice;
    render->add_option("--character", character, "Character NAME in the project")->required();
    output.addOptions(render);
    static bool silent = false;
    voice.addOptions(render, "The voice drives the character's mouth in time with the sound: its mouth shapes' "
                             "drawings, or else lips-apart and jaw-drop (docs/lipsync.md). The take's stored cues, "
                             "else cues made from its stored sound; with --audio, from that file");
    render->add_flag("--silent", silent, "No sound in the MP4 (by default it carries the take's stored sound)");
    render->callback([] {
        if (silent && !output.audio.empty())
            throw Error("--silent and --audio contradict each other");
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
        const bool voiced = p.schemaVersion() >= 8;
        CharacterVideoOptions options = output.options();
        // The take's own sound unless --audio names another or --silent none; a PNG folder has no sound.
        if (output.audio.empty() && !silent && voiced && fs::path(output.out).extension() == ".mp4")
            options.sound = db::takeSoundOnVideoClock(p.connection(), info.id, t);
        if (voice.enabled) {
            MouthCueTrack cues;
            if (!output.audio.empty())
                cues = voice.cues(output.audio, m.framesPerSecond());
            else if (voiced)
                cues = db::takeVoiceCues(p.connection(), info.id, voice.lipSyncOptions(m.framesPerSecond()));
            if (cues.empty())
                throw Error(project + ": take \"" + name + "\" has no sound and no mouth cues for --lipsync (give "
                            "the voice in --audio FILE)");
            voiceTheCurves(c, db::takeContext(p, info).faceTemplate, cues, m);
        }
        const CharacterVideoResult r = renderCharacterVideo(c, m, output.out, options);
        const std::string from = !output.audio.empty() ? output.audio : "the take";
        std::cout << output.out << ": " << r.frames << " frames of character \"" << c.name << "\" driven by take \""
                  << name << "\", " << r.size.width << "x" << r.size.height << ", " << r.codec << ", blend "
                  << output.blend << (r.audio ? ", sound from " + from : std::string()) << "\n";
    });
}

} // namespace coart::cli
