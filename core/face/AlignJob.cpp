#include "core/face/AlignJob.h"

#include "core/Error.h"
#include "core/face/Transform2D.h"
#include "core/io/ImageFile.h"
#include "core/io/VideoBackend.h"

#include <opencv2/imgproc.hpp>

#include <cstdio>
#include <filesystem>
#include <fstream>

namespace coart {
namespace {

namespace fs = std::filesystem;

void createFolder(const fs::path& dir)
{
    std::error_code ec;
    fs::create_directories(dir, ec);
    if (ec || !fs::is_directory(dir))
        throw Error(dir.string() + ": cannot create the output folder (" + ec.message() + ")");
}

std::string frameFileName(int frame)
{
    char name[32];
    std::snprintf(name, sizeof name, "%06d.png", frame);
    return name;
}

} // namespace

cv::Mat drawAlignOverlay(const cv::Mat& frame, const AlignedFace& face)
{
    cv::Mat out;
    if (frame.channels() == 1)
        cv::cvtColor(frame, out, cv::COLOR_GRAY2BGR);
    else
        out = frame.clone();
    const cv::Scalar green(80, 220, 80), yellow(0, 220, 255), red(40, 40, 230);
    const cv::Scalar state = face.lost ? red : face.found ? green : yellow;
    if (!face.lost && !face.canonical.empty()) {
        // The canonical frame's outline in the image: where the crop comes from.
        const cv::Matx23d toImage = invert(face.transform);
        const double w = face.canonical.cols, h = face.canonical.rows;
        std::vector<cv::Point> outline;
        for (const cv::Point2d c : {cv::Point2d(0, 0), cv::Point2d(w, 0), cv::Point2d(w, h), cv::Point2d(0, h)})
            outline.push_back(apply(toImage, c));
        cv::polylines(out, outline, true, state, 1, cv::LINE_AA);
    }
    for (const auto& p : face.points)
        cv::circle(out, cv::Point(cvRound(p.x * 4), cvRound(p.y * 4)), 8, green, -1, cv::LINE_AA, 2);
    if (!face.canonical.empty()) {
        const double fit = std::min(1.0, 0.45 * out.rows / face.canonical.rows);
        cv::Mat crop;
        cv::resize(face.canonical, crop, {}, fit, fit, cv::INTER_AREA);
        cv::cvtColor(crop, crop, cv::COLOR_GRAY2BGR);
        const cv::Rect at(4, 4, std::min(crop.cols, out.cols - 8), std::min(crop.rows, out.rows - 8));
        if (at.width > 0 && at.height > 0) {
            crop(cv::Rect(0, 0, at.width, at.height)).copyTo(out(at));
            cv::rectangle(out, at, state, 2);
        }
    } else {
        cv::putText(out, "lost", {8, 24}, cv::FONT_HERSHEY_SIMPLEX, 0.7, red, 2, cv::LINE_AA);
    }
    return out;
}

AlignJobResult alignFrames(FrameSource& source, FaceAligner& aligner, const std::string& outDir, bool preview,
                           const std::function<void(int frame)>& progress)
{
    const fs::path dir(outDir), frames = dir / "canonical";
    createFolder(frames);
    AlignJobResult result;
    result.csvPath = (dir / "align.csv").string();
    std::ofstream csv(result.csvPath, std::ios::binary);
    if (!csv)
        throw Error(result.csvPath + ": cannot write");
    csv << "frame,found,lost,confidence,t00,t01,t02,t10,t11,t12\n";

    // The preview is MJPG in an .avi (core/io/VideoWriter writes FFV1 and H.264 only): the backend's writer itself.
    std::unique_ptr<media::Writer> video;
    if (preview)
        result.previewPath = (dir / "preview.avi").string();
    const double fps = source.fps() > 0 ? source.fps() : 30;
    double confidenceSum = 0;
    cv::Mat frame;
    while (source.read(frame)) {
        const AlignedFace face = aligner.align(frame);
        const int n = result.frames++;
        result.found += face.found;
        result.lost += face.lost;
        confidenceSum += face.confidence;
        if (!face.lost) {
            const std::string png = (frames / frameFileName(n)).string();
            if (!writeImage(png, face.canonical))
                throw Error(png + ": cannot write");
        }
        const cv::Matx23d& t = face.transform;
        char row[256];
        std::snprintf(row, sizeof row, "%d,%d,%d,%.4f,%.6f,%.6f,%.4f,%.6f,%.6f,%.4f\n", n, face.found ? 1 : 0,
                      face.lost ? 1 : 0, face.confidence, t(0, 0), t(0, 1), t(0, 2), t(1, 0), t(1, 1), t(1, 2));
        csv << row;
        if (preview) {
            const cv::Mat overlay = drawAlignOverlay(frame, face);
            if (!video) {
                video = media::videoBackend().writer();
                if (!video->open(result.previewPath, cv::CAP_FFMPEG, media::fourcc('M', 'J', 'P', 'G'), fps,
                                 overlay.size(), true))
                    throw Error(result.previewPath + ": cannot open the preview video for writing");
            }
            video->write(overlay);
        }
        if (progress)
            progress(n);
    }
    if (!csv.flush())
        throw Error(result.csvPath + ": cannot write");
    result.meanConfidence = result.frames ? confidenceSum / result.frames : 0;
    return result;
}

} // namespace coart
