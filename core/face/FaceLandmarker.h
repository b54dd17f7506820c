#pragma once
// FaceLandmarker — dlib's HOG frontal face detector and its 68-point shape predictor (iBUG 300-W scheme), behind
// a pimpl: this header, FaceLandmarker.cpp and its private PredictorCache are the only place in the project that
// knows dlib exists.
//
// The 68-point model is Debian's libdlib-data file; its path is the constructor argument, else dlibModelPath()
// (core/io/DataPaths.h: $COART_DLIB_MODEL, then the install prefix's share/dlib, then /usr/share/dlib). Parsing
// it takes ≈0.5 s, so the first load leaves a flat copy in the user's cache folder that later processes map and
// evaluate in place (PredictorCache.h); instances created for the same path share one loaded model (the predictor
// is read-only once loaded), and the last model loaded stays in memory for the next instance; the HOG detector is
// decoded once per process and copied.
#include <opencv2/core.hpp>

#include <memory>
#include <string>
#include <vector>

namespace coart {

/// The model path used when none is given: dlibModelPath() (core/io/DataPaths.h).
std::string defaultDlibModelPath();

class FaceLandmarker {
public:
    /// One face found by the detector, in the coordinates of the image passed to detect().
    struct Detection {
        cv::Rect2d box;
        double score = 0; ///< the HOG SVM margin: 0 at dlib's threshold, ≈1 and above for clear frontal faces
    };

    /// `modelPath` empty → defaultDlibModelPath(). Throws coart::Error naming the path when the file is missing or
    /// is not a dlib shape predictor.
    explicit FaceLandmarker(const std::string& modelPath = {});
    ~FaceLandmarker();
    FaceLandmarker(FaceLandmarker&&) noexcept;
    FaceLandmarker& operator=(FaceLandmarker&&) noexcept;

    const std::string& modelPath() const;

    /// Faces in `grey` (CV_8UC1, continuous or not), best score first. `scale` resamples the image before
    /// detection (dlib finds faces down to ≈80 px: scale 2 finds ≈40 px faces, 0.5 halves the cost on big
    /// frames); boxes are returned in `grey`'s coordinates.
    std::vector<Detection> detect(const cv::Mat& grey, double scale = 1.0);

    /// The 68 landmarks fitted from `box` (a detector-style box, in `grey`'s coordinates), in dlib's order
    /// (0–16 jaw, 17–26 brows, 27–35 nose, 36–47 eyes, 48–67 mouth). `grey` is CV_8UC1.
    /// dlib returns whole-pixel landmarks; with `resolution` > 0 a face box narrower than that is fitted in a
    /// crop upsampled 2x, which gives the points half-pixel precision in `grey` (the fit's cost does not depend
    /// on the image size: only the upsampling of the crop is added).
    std::vector<cv::Point2f> fit(const cv::Mat& grey, const cv::Rect2d& box, double resolution = 0) const;

private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

} // namespace coart
