// coart render — drive a character (from a project or a folder) with muscle curves and write an MP4 or a PNG
// sequence.
#include "app/coart/CharacterSource.h"
#include "app/coart/Commands.h"
#include "core/Error.h"
#include "core/analyze/StreamAnalyzer.h"
#include "core/io/FrameSource.h"
#include "core/render/Compositor.h"
#include "core/render/CurvesCsv.h"
#include "core/render/FrameWriter.h"
#include "core/render/RenderCurves.h"

#include "db/ActorModels.h"

#include <opencv2/imgproc.hpp>

#include <iostream>
#include <memory>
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
        RenderOptions o;
        o.blend = parseBlendMode(blend);
        o.crossFadeFrames = crossFade;
        if (curvesFile.empty() == actor.empty())
            throw Error("give either the muscle curves (--curves curves.csv) or a trained actor and input "
                        "(--actor NAME INPUT)");
        if (!actor.empty() && (input.empty() || source.project.empty()))
            throw Error("--actor needs the project (PROJECT.coart --character NAME) and an INPUT to analyse");
        if (sideBySide && actor.empty())
            throw Error("--side-by-side needs --actor NAME INPUT (the input frames to show)");
        const LoadedCharacter l = source.load();
        const Character& c = l.character;
        MuscleCurves curves;
        std::vector<cv::Mat> inputs;
        if (!actor.empty()) {
            const ActorModel model = db::loadActorModel(db::Project::open(source.project, db::Project::Access::ReadOnly), actor);
            auto frames = openFrameSource(input);
            for (const CurveFrame& f : analyzeSource(*frames, model, {}, [&](const cv::Mat& in, const CurveFrame&) {
                     if (sideBySide)
                         inputs.push_back(in.clone());
                     return true;
                 })) {
                curves.frames.push_back(f.frame);
                curves.times.push_back(f.time);
                curves.levels.push_back(f.analysis.levels);
            }
        } else {
            curves = readCurvesCsv(curvesFile, l.faceTemplate);
        }
        o.size = size.empty() ? cv::Size(c.canvas().width & ~1, c.canvas().height & ~1) : parseSize(size);
        // Side by side: the input scaled to the character's height on the left.
        const int inputWidth = inputs.empty() ? 0 : (inputs[0].cols * o.size.height / inputs[0].rows) & ~1;
        FrameWriter writer(out, curves.framesPerSecond(), {o.size.width + inputWidth, o.size.height});
        renderCurves(c, curves, o, [&](int i, const cv::Mat& frame) {
            if (inputs.empty())
                return writer.write(frame);
            cv::Mat left, right = flatten(frame, cv::Scalar(255, 255, 255)), row;
            cv::resize(inputs[static_cast<std::size_t>(i)], left, {inputWidth, o.size.height});
            if (left.channels() == 1)
                cv::cvtColor(left, left, cv::COLOR_GRAY2BGR);
            cv::hconcat(left, right, row);
            writer.write(row);
        });
        std::cout << out << ": " << writer.written() << " frames of character \"" << c.name << "\", " << o.size.width
                  << "x" << o.size.height << ", " << (writer.isVideo() ? writer.fourcc() : std::string("PNG"))
                  << ", blend " << blend << "\n";
    });
}

} // namespace coart::cli
