#include "core/face/FaceAligner.h"

#include "core/Error.h"
#include "core/face/LandmarkAligner.h"
#include "core/face/MarkerAligner.h"

#include <opencv2/imgproc.hpp>

namespace coart {
namespace {

constexpr int kMinFrameSide = 16;

std::string depthName(int depth)
{
    switch (depth) {
    case CV_8U: return "8-bit";
    case CV_8S: return "signed 8-bit";
    case CV_16U: return "16-bit";
    case CV_16S: return "signed 16-bit";
    case CV_32S: return "32-bit integer";
    case CV_32F: return "float";
    case CV_64F: return "double";
    default: return "unknown-depth";
    }
}

void validate(const AlignerOptions& o)
{
    if (o.canonicalSize.width < 16 || o.canonicalSize.height < 16)
        throw Error("aligner option canonicalSize " + std::to_string(o.canonicalSize.width) + "x" +
                    std::to_string(o.canonicalSize.height) + ": must be at least 16x16");
    if (!(o.fps > 0))
        throw Error("aligner option fps: must be positive");
    if (!(o.smoothing.minCutoff > 0) || !(o.smoothing.derivativeCutoff > 0) || o.smoothing.beta < 0)
        throw Error("aligner option smoothing: cut-offs must be positive and beta non-negative");
    if (o.holdFrames < 0)
        throw Error("aligner option holdFrames: must not be negative");
    if (!o.reference.empty() && (o.reference.type() != CV_8UC1 || o.reference.size() != o.canonicalSize))
        throw Error("aligner option reference: must be an 8-bit grey image of the canonical size");
}

} // namespace

bool smoothsByDefault(const std::string& aligner)
{
    if (aligner == "markers")
        return false;
    if (aligner == "landmarks")
        return true;
    throw Error("aligner \"" + aligner + "\": unknown; use landmarks or markers");
}

FaceAligner::FaceAligner(AlignerOptions options) : options_(std::move(options))
{
    validate(options_);
    if (!options_.reference.empty())
        reference_.emplace(options_.reference);
}

cv::Mat FaceAligner::toGrey(const cv::Mat& frame)
{
    const std::string who = name() + " aligner: ";
    if (frame.empty())
        throw Error(who + "the frame is empty");
    if (frame.cols < kMinFrameSide || frame.rows < kMinFrameSide)
        throw Error(who + "the frame is " + std::to_string(frame.cols) + "x" + std::to_string(frame.rows) +
                    "; it must be at least " + std::to_string(kMinFrameSide) + "x" + std::to_string(kMinFrameSide));
    if (frame.depth() != CV_8U)
        throw Error(who + "the frame is " + depthName(frame.depth()) + "; convert it to 8-bit grey or BGR first");
    if (frame.channels() == 1)
        return frame;
    if (frame.channels() == 3) {
        cv::cvtColor(frame, grey_, cv::COLOR_BGR2GRAY);
        return grey_;
    }
    throw Error(who + "the frame has " + std::to_string(frame.channels()) +
                " channels; it must be grey (1) or BGR (3) — drop the alpha channel first");
}

void FaceAligner::warp(const cv::Mat& grey, AlignedFace& face)
{
    if (reference_)
        face.transform = reference_->registerFrame(grey, face.transform);
    cv::warpAffine(grey, face.canonical, cv::Mat(face.transform), options_.canonicalSize, cv::INTER_LINEAR,
                   cv::BORDER_REPLICATE);
    face.normalised = normaliseLighting(face.canonical, options_.lighting);
}

void FaceAligner::forgetRegistration()
{
    if (reference_)
        reference_->reset();
}

std::vector<std::string> alignerNames() { return {"landmarks", "markers"}; }

std::unique_ptr<FaceAligner> createAligner(const std::string& name, const AlignerOptions& options)
{
    if (name == "landmarks")
        return std::make_unique<LandmarkAligner>(options);
    if (name == "markers")
        return std::make_unique<MarkerAligner>(options);
    throw Error("aligner \"" + name + "\": unknown; use landmarks or markers");
}

} // namespace coart
