// coart render — drive a character (from a project or a folder) with muscle curves and write an MP4 or a PNG
// sequence.
#include "app/coart/CharacterSource.h"
#include "app/coart/Commands.h"
#include "app/coart/RenderOutput.h"
#include "app/coart/VoiceOptions.h"
#include "core/Error.h"
#include "core/pipeline/CharacterVideo.h"
#include "core/pipeline/VoicedCurves.h"
#include "core/render/CurvesCsv.h"

#include "db/ActorModels.h"

#include <iostream>

namespace coart::cli {

void addRenderCommand(CLI::App& app)
{
    auto* cmd = app.add_subcommand("render", "Render a character driven by muscle curves to an MP4 or PNG frames");
    static CharacterSource source;
    static RenderOutput output;
    static std::string curvesFile, actor, input;
    static bool sideBySide = false;
    static VoiceOptions voice;
    source.addOptions(cmd);
    // What drives the character: curves from a file, or a trained actor analysing a video (same MuscleCurves).
    cmd->add_option("--curves", curvesFile, "Muscle curves CSV: frame,time,<the template's muscle names>");
    cmd->add_option("--actor", actor, "Analyse INPUT with this trained actor of the project instead of --curves");
    cmd->add_option("INPUT", input, "With --actor: the video, image or image folder to analyse");
    cmd->add_flag("--side-by-side", sideBySide, "With --actor: the input frame beside the character");
    output.addOptions(cmd);
    voice.addOptions(cmd, "With --curves and --audio: the voice drives the character's mouth in time with the sound: "
                          "its mouth shapes' drawings, or else lips-apart and jaw-drop (docs/lipsync.md)");
    cmd->callback([] {
        CharacterVideoOptions v = output.options();
        v.sideBySide = sideBySide;
        if (curvesFile.empty() == actor.empty())
            throw Error("give either the muscle curves (--curves curves.csv) or a trained actor and input "
                        "(--actor NAME INPUT)");
        if (!actor.empty() && (input.empty() || source.project.empty()))
            throw Error("--actor needs the project (PROJECT.coart --character NAME) and an INPUT to analyse");
        if (sideBySide && actor.empty())
            throw Error("--side-by-side needs --actor NAME INPUT (the input frames to show)");
        if (voice.enabled && (curvesFile.empty() || output.audio.empty()))
            throw Error("--lipsync needs --curves FILE and the voice in --audio FILE (with --actor: coart analyze "
                        "--lipsync writes the curves)");
        const LoadedCharacter l = source.load();
        const Character& c = l.character;
        const std::string& out = output.out;
        MuscleCurves curves;
        if (actor.empty())
            curves = readCurvesCsv(curvesFile, l.faceTemplate);
        if (voice.enabled)
            voiceTheCurves(c, l.faceTemplate, voice.cues(output.audio, curves.framesPerSecond()), curves);
        const CharacterVideoResult r =
            actor.empty()
                ? renderCharacterVideo(c, curves, out, v)
                : analyzeAndRenderCharacterVideo(
                      c, db::loadActorModel(db::Project::open(source.project, db::Project::Access::ReadOnly), actor),
                      input, out, v);
        std::cout << out << ": " << r.frames << " frames of character \"" << c.name << "\", " << r.size.width << "x"
                  << r.size.height << ", " << r.codec << ", blend " << output.blend;
        if (r.audio)
            std::cout << ", sound from " << output.audio;
        std::cout << "\n";
    });
}

} // namespace coart::cli
