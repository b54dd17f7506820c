// coart render — drive a character (from a project or a folder) with muscle curves and write an MP4 or a PNG
// sequence.
#include "app/coart/CharacterSource.h"
#include "app/coart/Commands.h"
#include "core/Error.h"
#include "core/render/CurvesCsv.h"
#include "core/render/FrameWriter.h"
#include "core/render/RenderCurves.h"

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
    static std::string curvesFile, out, size, blend = "hard";
    static int crossFade = 0;
    source.addOptions(cmd);
    // What drives the character. Only curves for now; `--actor NAME INPUT` (analyse a video live) is the other
    // driver and goes next to it, producing the same MuscleCurves.
    cmd->add_option("--curves", curvesFile, "Muscle curves CSV: frame,time,<16 muscle names>");
    cmd->add_option("--out", out, "out.mp4 (H.264) or a folder for PNG frames")->required();
    cmd->add_option("--size", size, "Output WIDTHxHEIGHT (default: the character's canvas); aspect kept");
    cmd->add_option("--blend", blend, "hard (nearest state) or linear (two nearest states)")->capture_default_str();
    cmd->add_option("--cross-fade", crossFade, "Cross-fade state changes over this many frames (0: none)")
        ->check(CLI::NonNegativeNumber);
    cmd->callback([] {
        RenderOptions o;
        o.blend = parseBlendMode(blend);
        o.crossFadeFrames = crossFade;
        if (curvesFile.empty())
            throw Error("give the muscle curves to render with --curves curves.csv");
        const LoadedCharacter l = source.load();
        const Character& c = l.character;
        const MuscleCurves curves = readCurvesCsv(curvesFile, l.faceTemplate);
        o.size = size.empty() ? cv::Size(c.canvas().width & ~1, c.canvas().height & ~1) : parseSize(size);
        FrameWriter writer(out, curves.framesPerSecond(), o.size);
        renderCurves(c, curves, o, [&](int, const cv::Mat& frame) { writer.write(frame); });
        std::cout << out << ": " << writer.written() << " frames of character \"" << c.name << "\", " << o.size.width
                  << "x" << o.size.height << ", " << (writer.isVideo() ? writer.fourcc() : std::string("PNG"))
                  << ", blend " << blend << "\n";
    });
}

} // namespace coart::cli
