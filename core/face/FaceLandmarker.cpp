// With PredictorCache.cpp, the one file that includes dlib (it compiles slowly: keep it small and stable). See
// FaceLandmarker.h.
#include "core/face/FaceLandmarker.h"
#include "core/face/PredictorCache.h"

#include "core/Error.h"
#include "core/io/DataPaths.h"

#include <dlib/image_processing.h>
#include <dlib/image_processing/frontal_face_detector.h>
#include <dlib/revision.h>
#include <opencv2/imgproc.hpp>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <mutex>

#include <unistd.h>

namespace coart {
namespace {

// A zero-copy view of an 8-bit grey cv::Mat that satisfies dlib's generic image interface
// (dlib/image_processing/generic_image.h). dlib's own cv_image goes through the removed IplImage API.
struct GreyView {
    const cv::Mat* mat;
};
// Found by argument-dependent lookup from dlib's templates.
long num_rows(const GreyView& v) { return v.mat->rows; }
long num_columns(const GreyView& v) { return v.mat->cols; }
long width_step(const GreyView& v) { return static_cast<long>(v.mat->step[0]); }
const void* image_data(const GreyView& v) { return v.mat->data; }

} // namespace
} // namespace coart

namespace dlib {
template <>
struct image_traits<coart::GreyView> {
    using pixel_type = unsigned char;
};
} // namespace dlib

namespace coart {
namespace {

void requireGrey(const cv::Mat& grey, const char* what)
{
    if (grey.empty() || grey.type() != CV_8UC1)
        throw Error(std::string("FaceLandmarker::") + what + ": expects a non-empty 8-bit grey image (CV_8UC1)");
}

// Where decoded dlib models are kept between runs: $XDG_CACHE_HOME/coart, else ~/.cache/coart; empty when neither
// is known.
std::filesystem::path cacheFolder()
{
    const char* xdg = std::getenv("XDG_CACHE_HOME");
    const char* home = std::getenv("HOME");
    if (xdg && *xdg)
        return std::filesystem::path(xdg) / "coart";
    if (home && *home)
        return std::filesystem::path(home) / ".cache" / "coart";
    return {};
}

// A loaded 68-point model: parsed by dlib, or mapped from the cache (PredictorCache.h); the two fit alike.
struct Predictor {
    std::unique_ptr<const dlib::shape_predictor> parsed;
    std::unique_ptr<const face_detail::MappedShapePredictor> mapped;

    dlib::full_object_detection operator()(const GreyView& image, const dlib::rectangle& box) const
    {
        return mapped ? (*mapped)(image, box) : (*parsed)(image, box);
    }
    unsigned long parts() const { return mapped ? mapped->num_parts() : parsed->num_parts(); }
};

// Loaded predictors shared by path: the file is 99 MB and takes ≈0.5 s to parse. The last one loaded stays loaded
// after its landmarkers are gone, so a process that makes aligner after aligner (training aligns the neutral clip,
// then every clip registered; the studio's previews) loads it once.
std::shared_ptr<const Predictor> loadPredictor(const std::string& path)
{
    static std::mutex mutex;
    static std::map<std::string, std::weak_ptr<const Predictor>> cache;
    static std::shared_ptr<const Predictor> last;
    const std::lock_guard lock(mutex);
    if (auto loaded = cache[path].lock())
        return loaded;
    std::error_code ec;
    if (!std::filesystem::is_regular_file(path, ec))
        throw Error("dlib landmark model " + path +
                    ": file not found (install Debian's libdlib-data, or set COART_DLIB_MODEL or the aligner's "
                    "model option to shape_predictor_68_face_landmarks.dat)");
    // dlib's parser takes ≈0.5 s over the 99 MB file, most of a short `coart analyze`; the flat copy made the first
    // time (PredictorCache.h) is mapped in a few milliseconds. The cache is only a cache: missing, stale, damaged or
    // unwritable, the model is parsed as before.
    auto predictor = std::make_shared<Predictor>();
    face_detail::PredictorKey key;
    std::filesystem::path cacheFile;
    if (const std::filesystem::path dir = cacheFolder(); !dir.empty()) {
        try {
            key = face_detail::predictorKey(path);
            cacheFile = face_detail::predictorCacheFile(dir, key);
            predictor->mapped = face_detail::MappedShapePredictor::open(cacheFile, key);
        } catch (const std::filesystem::filesystem_error&) {
            cacheFile.clear();
        }
    }
    if (!predictor->mapped) {
        auto parsed = std::make_unique<dlib::shape_predictor>();
        try {
            dlib::deserialize(path) >> *parsed;
        } catch (const std::exception& e) {
            throw Error("dlib landmark model " + path + ": not a dlib shape predictor (" + e.what() + ")");
        }
        if (!cacheFile.empty() && parsed->num_parts() == 68)
            face_detail::writePredictorCache(cacheFile, key, *parsed);
        predictor->parsed = std::move(parsed);
    }
    if (predictor->parts() != 68)
        throw Error("dlib landmark model " + path + ": has " + std::to_string(predictor->parts()) +
                    " landmarks; the aligner needs the 68-point iBUG model");
    cache[path] = predictor;
    last = predictor;
    return predictor;
}

// The decoded detector's file in cacheFolder(), named after dlib's version, whose detector it is.
std::filesystem::path detectorCachePath()
{
    const std::filesystem::path dir = cacheFolder();
    if (dir.empty())
        return {};
    return dir / ("frontal_face_detector-dlib-" + std::to_string(DLIB_MAJOR_VERSION) + "." +
                  std::to_string(DLIB_MINOR_VERSION) + "." + std::to_string(DLIB_PATCH_VERSION) + ".dat");
}

// dlib's HOG detector is stored compressed in its library, and decoding it (get_frontal_face_detector()) took
// 0.35 s of CPU, more than a quarter of a whole `coart analyze` of a 72-frame clip; read back uncompressed it takes
// 0.03 s. So the first process decodes it and leaves it, uncompressed (155 kB), in the user's cache folder
// (written to a temporary name, then renamed, so a concurrent reader never sees half of it); later processes read
// that, and fall back to decoding when it is missing, unreadable or not a detector. Each landmarker gets a copy of
// the process's one detector (0.1 ms), since detecting writes to the detector's scratch buffers.
dlib::frontal_face_detector decodeDetector()
{
    const std::filesystem::path cache = detectorCachePath();
    if (!cache.empty()) {
        std::ifstream in(cache, std::ios::binary);
        if (in) {
            try {
                dlib::frontal_face_detector cached;
                dlib::deserialize(cached, in);
                if (cached.num_detectors() > 0)
                    return cached;
            } catch (const std::exception&) {
                // a stale or damaged cache: decode again and replace it
            }
        }
    }
    dlib::frontal_face_detector decoded = dlib::get_frontal_face_detector();
    if (!cache.empty()) {
        std::error_code ec;
        std::filesystem::create_directories(cache.parent_path(), ec);
        const std::filesystem::path part = cache.string() + "." + std::to_string(::getpid()) + ".part";
        {
            std::ofstream out(part, std::ios::binary);
            if (out) {
                dlib::serialize(decoded, out);
                out.close();
            }
            if (!out)
                std::filesystem::remove(part, ec);
        }
        if (std::filesystem::exists(part, ec))
            std::filesystem::rename(part, cache, ec); // a read-only cache folder is no error: the next run decodes
    }
    return decoded;
}

const dlib::frontal_face_detector& detectorPrototype()
{
    static const dlib::frontal_face_detector prototype = decodeDetector();
    return prototype;
}

} // namespace

std::string defaultDlibModelPath() { return dlibModelPath(); }

struct FaceLandmarker::Impl {
    std::string path;
    std::shared_ptr<const Predictor> predictor;
    dlib::frontal_face_detector detector = detectorPrototype();
};

FaceLandmarker::FaceLandmarker(const std::string& modelPath) : impl_(std::make_unique<Impl>())
{
    impl_->path = modelPath.empty() ? defaultDlibModelPath() : modelPath;
    impl_->predictor = loadPredictor(impl_->path);
}

FaceLandmarker::~FaceLandmarker() = default;
FaceLandmarker::FaceLandmarker(FaceLandmarker&&) noexcept = default;
FaceLandmarker& FaceLandmarker::operator=(FaceLandmarker&&) noexcept = default;

const std::string& FaceLandmarker::modelPath() const { return impl_->path; }

std::vector<FaceLandmarker::Detection> FaceLandmarker::detect(const cv::Mat& grey, double scale)
{
    requireGrey(grey, "detect");
    if (!(scale > 0.05 && scale <= 8))
        throw Error("FaceLandmarker::detect: scale " + std::to_string(scale) + " is outside (0.05, 8]");
    cv::Mat scaled = grey;
    if (scale != 1.0)
        cv::resize(grey, scaled, {}, scale, scale, scale > 1 ? cv::INTER_LINEAR : cv::INTER_AREA);
    std::vector<dlib::rect_detection> found;
    impl_->detector(GreyView{&scaled}, found);
    std::vector<Detection> out;
    for (const auto& d : found) // dlib returns them sorted by confidence
        out.push_back({cv::Rect2d(d.rect.left() / scale, d.rect.top() / scale, (d.rect.width()) / scale,
                                  (d.rect.height()) / scale),
                       d.detection_confidence});
    return out;
}

std::vector<cv::Point2f> FaceLandmarker::fit(const cv::Mat& grey, const cv::Rect2d& box, double resolution) const
{
    requireGrey(grey, "fit");
    if (!(box.width > 1 && box.height > 1))
        throw Error("FaceLandmarker::fit: the face box is empty");
    // Fit in place, or in a crop upsampled 2x (margin: a quarter of the box, where dlib's features reach).
    // pyrUp is the cheapest smooth 2x upsampling; its pixel 2x sits on the crop's pixel x.
    double scale = 1;
    cv::Point2d origin(0, 0);
    cv::Mat image = grey;
    if (resolution > 0 && box.width < resolution) {
        const cv::Rect crop = cv::Rect(cv::Rect2d(box.x - box.width / 4, box.y - box.height / 4, 1.5 * box.width,
                                                  1.5 * box.height)) &
                              cv::Rect(0, 0, grey.cols, grey.rows);
        if (crop.width > 1 && crop.height > 1) {
            scale = 2;
            origin = crop.tl();
            cv::pyrUp(grey(crop), image);
        }
    }
    const auto at = [&](double v, double o) { return std::lround((v - o) * scale); };
    const auto back = [&](long v, double o) { return static_cast<float>(o + v / scale); };
    const dlib::rectangle r(at(box.x, origin.x), at(box.y, origin.y), at(box.x + box.width, origin.x) - 1,
                            at(box.y + box.height, origin.y) - 1);
    const dlib::full_object_detection shape = (*impl_->predictor)(GreyView{&image}, r);
    std::vector<cv::Point2f> points(shape.num_parts());
    for (unsigned long i = 0; i < shape.num_parts(); ++i)
        points[i] = {back(shape.part(i).x(), origin.x), back(shape.part(i).y(), origin.y)};
    return points;
}

} // namespace coart
