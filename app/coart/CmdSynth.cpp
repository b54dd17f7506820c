// coart synth — the synthetic actor: training sessions, performances and a contact sheet of its muscles.
#include "app/coart/Commands.h"
#include "core/Error.h"
#include "core/io/ImageFile.h"
#include "core/io/SizeText.h"
#include "core/synth/ContactSheet.h"
#include "core/synth/PerformanceGenerator.h"
#include "core/synth/SessionGenerator.h"


#include <chrono>
#include <iostream>

namespace coart::cli {

namespace {

double secondsSince(std::chrono::steady_clock::time_point t0)
{
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

} // namespace

void addSynthCommand(CLI::App& app)
{
    auto* cmd = app.add_subcommand("synth", "The synthetic actor: training sessions, performances, a muscle contact sheet");
    cmd->require_subcommand(1);

    static int identity = 0;
    static std::uint64_t seed = 0;
    static std::string out, size = "360x240";
    static bool markers = false, coarticulation = false, grey = false, talk = false, natural = false;
    static double fps = 30, seconds = 10;

    auto common = [&](CLI::App* sub) {
        sub->add_option("--identity", identity, "The person (any integer; same number, same face)")->required();
        sub->add_option("--seed", seed, "Seed of the jitter and the expression sequence")->required();
        sub->add_option("--out", out, "Output folder")->required();
        sub->add_option("--size", size, "Frame size WIDTHxHEIGHT (default 360x240)");
        sub->add_flag("--markers", markers, "Wear the four-marker head frame (paper §4)");
        sub->add_flag("--grey", grey, "Write grey instead of colour video");
    };

    auto* session = cmd->add_subcommand("session", "Write a training session: one FFV1 .mkv per clip and manifest.json");
    common(session);
    session->add_option("--fps", fps, "Frames per second (default 30)");
    session->add_flag("--coarticulation", coarticulation, "Add co-articulation gestures (sad, wince, smile-pinch, grimace)");
    session->add_flag("--natural", natural,
                      "An actor as a camera records one: blinks (some half), glances, breathing and a few words in the "
                      "clips that do not train those regions, time between gestures, a neutral clip that is not still");
    session->callback([] {
        SessionOptions o;
        o.identity = identity;
        o.seed = seed;
        o.size = parseSizeText(size, "--size");
        o.fps = fps;
        o.markers = markers;
        o.coarticulation = coarticulation;
        o.natural = natural;
        o.colour = !grey;
        const auto t0 = std::chrono::steady_clock::now();
        const SessionManifest m = generateSession(o, out);
        int frames = 0;
        for (const auto& c : m.clips)
            frames += c.frames;
        std::cout << out << "/manifest.json: " << m.clips.size() << " clips, " << frames << " frames in " << secondsSince(t0) << " s\n";
    });

    auto* performance = cmd->add_subcommand("performance", "Write a performance video (performance.mkv) and truth.csv");
    common(performance);
    performance->add_option("--seconds", seconds, "Length in seconds (default 10)");
    performance->add_flag("--talk", talk, "The performer talks: jaw and lips open syllable by syllable (truth: lips-apart, jaw-drop)");
    performance->callback([] {
        PerformanceOptions o;
        o.identity = identity;
        o.seed = seed;
        o.seconds = seconds;
        o.size = parseSizeText(size, "--size");
        o.markers = markers;
        o.colour = !grey;
        o.talk = talk;
        const auto t0 = std::chrono::steady_clock::now();
        const TruthTable truth = generatePerformance(o, out);
        std::cout << out << "/performance.mkv: " << truth.rows.size() << " frames in " << secondsSince(t0) << " s; truth in " << out
                  << "/truth.csv\n";
    });

    auto* sheet = cmd->add_subcommand("sheet", "Write a contact sheet (PNG) of every muscle at 0, 0.5 and 1");
    static int sheetIdentity = 0;
    static std::string sheetOut;
    sheet->add_option("--identity", sheetIdentity, "The person")->required();
    sheet->add_option("--out", sheetOut, "Output PNG")->required();
    sheet->callback([] {
        const cv::Mat3b image = renderContactSheet(sheetIdentity);
        bool ok = false;
        try {
            ok = writeImage(sheetOut, image);
        } catch (const cv::Exception& e) {
            throw Error(sheetOut + ": cannot write image (" + e.what() + ")");
        }
        if (!ok)
            throw Error(sheetOut + ": cannot write image (check the folder and the extension, e.g. .png)");
        std::cout << sheetOut << ": " << image.cols << "x" << image.rows << "\n";
    });
}

} // namespace coart::cli
