// coart render — drive a character (from a project or a folder) with muscle curves and write an MP4 or a PNG
// sequence.
#include "app/coart/CharacterSource.h"
#include "app/coart/Commands.h"
#include "core/Error.h"
#include "core/pipeline/CharacterVideo.h"
#include "core/render/CurvesCsv.h"

#include "db/ActorModels.h"

#include <iostream>
#include <regex>

namespace coart::cli {

namespace {

cv::Size parseSize(const std::string& text)
{
    std::smatch m;
    static const std::regex pattern(R"((\d{1,5})x(\d{1,5}))");
    if (!std::regex_match(text, m, pattern) || std::stoi(m[1]) < 2 || std::stoi(m[2]) < 2)
        throw Error("--size \"" + text + "\" is not WIDTHxHEIGHT (e.g. 512x512)");
    return {std::stoi(m[1]), std::stoi(m[2])};
}

} // namespace

void addRenderCommand(CLI::App& app)
{
    auto* cmd = app.add_subcommand("render", "Render a character driven by muscle curves to an MP4 or PNG frames");
    static CharacterSource source;
    static std::string curvesFile, out, size, blend = "hard", actor, input;
    static int crossFade = 0;
    static bool sideBySide = false;
    source.addOptions(cmd);
    // What drives the character: curves from a file, or a trained actor analysing a video (same MuscleCurves).
    cmd->add_option("--curves", curvesFile, "Muscle curves CSV: frame,time,<16 muscle names>");
    cmd->add_option("--actor", actor, "Analyse INPUT with this trained actor of the project instead of --curves");
    cmd->add_option("INPUT", input, "With --actor: the video, image or image folder to analyse");
    cmd->add_flag("--side-by-side", sideBySide, "With --actor: the input frame beside the character");
    cmd->add_option("--out", out, "out.mp4 (H.264) or a folder for PNG frames")->required();
    cmd->add_option("--size", size, "Output WIDTHxHEIGHT (default: the character's canvas); aspect kept");
    cmd->add_option("--blend", blend, "hard (nearest state) or linear (two nearest states)")->capture_default_str();
    cmd->add_option("--cross-fade", crossFade, "Cross-fade state changes over this many frames (0: none)")
        ->check(CLI::NonNegativeNumber);
    cmd->callback([] {
        CharacterVideoOptions v;
        v.render.blend = parseBlendMode(blend);
        v.render.crossFadeFrames = crossFade;
        v.sideBySide = sideBySide;
        if (curvesFile.empty() == actor.empty())
            throw Error("give either the muscle curves (--curves curves.csv) or a trained actor and input "
                        "(--actor NAME INPUT)");
        if (!actor.empty() && (input.empty() || source.project.empty()))
            throw Error("--actor needs the project (PROJECT.coart --character NAME) and an INPUT to analyse");
        if (sideBySide && actor.empty())
            throw Error("--side-by-side needs --actor NAME INPUT (the input frames to show)");
        const LoadedCharacter l = source.load();
        const Character& c = l.character;
        if (!size.empty())
            v.render.size = parseSize(size);
        const CharacterVideoResult r =
            actor.empty()
                ? renderCharacterVideo(c, readCurvesCsv(curvesFile, l.faceTemplate), out, v)
                : analyzeAndRenderCharacterVideo(
                      c, db::loadActorModel(db::Project::open(source.project, db::Project::Access::ReadOnly), actor),
                      input, out, v);
        std::cout << out << ": " << r.frames << " frames of character \"" << c.name << "\", " << r.size.width << "x"
                  << r.size.height << ", " << r.codec << ", blend " << blend << "\n";
    });
}

} // namespace coart::cli
