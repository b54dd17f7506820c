// coart align — normalise every frame of a video, an image or a folder of images to the canonical face
// (paper §4): canonical PNGs, align.csv and optionally an overlay video (core/face/AlignJob.h).
#include "app/coart/Commands.h"
#include "core/Error.h"
#include "core/face/AlignJob.h"

#include <iostream>

namespace coart::cli {

void addAlignCommand(CLI::App& app)
{
    auto* cmd = app.add_subcommand("align", "Warp each frame to the canonical face and normalise its lighting");
    static std::string input, out, aligner = "landmarks", lighting = "dog", model, smoothing;
    static bool preview = false, noSmooth = false;
    cmd->add_option("INPUT", input, "A video, an image or a folder of images")->required();
    cmd->add_option("--out", out, "Output folder: canonical/NNNNNN.png, align.csv, preview.avi")->required();
    cmd->add_option("--aligner", aligner, "landmarks (dlib 68 points, default) or markers (the paper's head frame)")
        ->check(CLI::IsMember({"landmarks", "markers"}));
    cmd->add_option("--lighting", lighting, "dog (default), laplacian (the paper's 3x3 kernel), log or none")
        ->check(CLI::IsMember({"laplacian", "log", "dog", "none"}));
    cmd->add_flag("--preview", preview, "Also write preview.avi: the frames with landmarks and the canonical crop");
    cmd->add_option("--dlib-model", model, "The 68-point dlib model (default: $COART_DLIB_MODEL or Debian's)");
    cmd->add_option("--transform-smoothing", smoothing,
                    "one-euro or none: filter the transform over time (default: none with markers, one-euro with "
                    "landmarks)")
        ->check(CLI::IsMember({"one-euro", "none"}));
    cmd->add_flag("--no-smooth", noSmooth, "Same as --transform-smoothing none");
    cmd->callback([] {
        const auto source = openFrameSource(input);
        AlignerOptions o;
        o.lighting = parseLighting(lighting);
        o.modelPath = model;
        o.smooth = noSmooth ? std::optional<bool>(false) : parseTransformSmoothing(smoothing);
        if (source->fps() > 0)
            o.fps = source->fps();
        const auto faceAligner = createAligner(aligner, o);
        const AlignJobResult r = alignFrames(*source, *faceAligner, out, preview);
        std::cout << input << ": " << r.frames << " frames, " << r.found << " found, " << r.lost
                  << " lost, mean confidence " << r.meanConfidence << " → " << r.csvPath << "\n";
        if (!r.previewPath.empty())
            std::cout << "preview: " << r.previewPath << "\n";
    });
}

} // namespace coart::cli
