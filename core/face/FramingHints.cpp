#include "core/face/FramingHints.h"

#include <opencv2/imgproc.hpp>

#include <cmath>

namespace coart {

std::vector<std::string> framingHints(const cv::Mat& frame, const AlignedFace& face, const FramingOptions& o)
{
    std::vector<std::string> hints;
    if (frame.empty())
        return {"no picture"};
    cv::Mat grey = frame;
    if (frame.channels() == 3)
        cv::cvtColor(frame, grey, cv::COLOR_BGR2GRAY);
    const double brightness = cv::mean(grey)[0];
    if (brightness < o.minBrightness)
        hints.push_back("too dark: add light in front of the face (mean level " +
                        std::to_string(static_cast<int>(brightness)) + " of 255)");
    if (face.lost) {
        hints.push_back("no face found: look into the camera, the whole face in the picture");
        return hints;
    }
    if (face.points.size() == 68) {
        const cv::Rect box = cv::boundingRect(face.points);
        if (box.height < o.minFaceHeight * frame.rows)
            hints.push_back("too far: come closer (the face fills " +
                            std::to_string(static_cast<int>(100.0 * box.height / frame.rows)) + " % of the height)");
        // dlib's 68 points: 36 and 45 the outer eye corners, 30 the nose tip.
        const cv::Point2f eyes = (face.points[36] + face.points[45]) * 0.5f;
        const double distance = cv::norm(face.points[45] - face.points[36]);
        if (distance > 0 && std::abs(face.points[30].x - eyes.x) > o.maxTurn * distance)
            hints.push_back(std::string("head turned: look straight into the camera (turned to the ") +
                            (face.points[30].x < eyes.x ? "left" : "right") + " in the picture)");
    }
    return hints;
}

} // namespace coart
