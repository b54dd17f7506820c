#pragma once
// PredictorCache — dlib's 68-point shape predictor kept as flat arrays in the user's cache folder and evaluated
// where it lies (memory-mapped), so a process starts in a few milliseconds instead of the ≈0.5 s dlib's parser
// takes over the 99 MB .dat file (it decodes 25 million floats one portable-encoded number at a time) or the
// ≈0.2 s of copying the same numbers into dlib's 120,000 small matrices.
//
// Private to core/face: only FaceLandmarker.cpp includes it (with PredictorCache.cpp, the only files that see dlib).
// The arrays are exactly what dlib's deserialize() fills, and MappedShapePredictor runs dlib's own cascade
// (shape_predictor::operator(), with dlib's feature extraction and transforms) over them, so its fits are dlib's,
// to the bit. A cache is keyed by the model file's path, size and modification time: a changed model is parsed
// again and the cache rewritten; a cache that is missing, cut short, inconsistent, of another format version or
// of another model is ignored.
#include <dlib/image_processing/shape_predictor.h>

#include <cstdint>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

namespace coart::face_detail {

/// What identifies the model file a cache was made from.
struct PredictorKey {
    std::string path;          ///< the model's canonical path
    unsigned long long size = 0;
    long long mtimeNs = 0;     ///< last modification, nanoseconds since the file clock's epoch
};

/// The key of the model file `model`; throws std::filesystem::filesystem_error when it cannot be read.
PredictorKey predictorKey(const std::filesystem::path& model);

/// Where the cache of a model with `key` lives under `cacheDir` (one file per model path).
std::filesystem::path predictorCacheFile(const std::filesystem::path& cacheDir, const PredictorKey& key);

/// Writes `predictor` as the cache `file` of `key`'s model (to a temporary name, then renamed, so a reader never
/// sees half of it and a mapped cache is never changed under its reader); false when the folder cannot be written
/// or the model's cascade is not regular (every tree of one depth, every level one feature count — dlib's trainer
/// makes them so), which is no error for the caller: it keeps the parsed model.
bool writePredictorCache(const std::filesystem::path& file, const PredictorKey& key, const dlib::shape_predictor& predictor);

/// A predictor evaluated over a mapped cache file.
class MappedShapePredictor {
public:
    /// The cache `file` mapped when it exists, was made from `key`'s model and is consistent; null otherwise.
    /// Never throws for a bad cache: it is only a cache.
    static std::unique_ptr<MappedShapePredictor> open(const std::filesystem::path& file, const PredictorKey& key);
    ~MappedShapePredictor();
    MappedShapePredictor(const MappedShapePredictor&) = delete;
    MappedShapePredictor& operator=(const MappedShapePredictor&) = delete;

    unsigned long num_parts() const { return static_cast<unsigned long>(initial_.size() / 2); }

    /// dlib::shape_predictor::operator()(img, rect), over the mapped arrays.
    template <typename Image>
    dlib::full_object_detection operator()(const Image& img, const dlib::rectangle& rect) const
    {
        dlib::matrix<float, 0, 1> current = initial_;
        std::vector<float> features;
        const std::size_t n = static_cast<std::size_t>(initial_.size());
        // A cascade's trees depend on its features only, so all their leaves are found first and then added in
        // dlib's order (the same sums, to the bit), each leaf fetched a few trees before it is added. Walked and
        // added tree after tree, every leaf (n floats somewhere in the mapping's 66 MB) was a cache miss the fit
        // waited for, one after another: in the live pipeline, whose other work evicts them between frames, the
        // fit took twice BM_LandmarkFit's time.
        std::vector<const float*> leaf(trees_);
        float* const sum = &current(0);
        for (std::uint32_t c = 0; c < cascades_; ++c) {
            dlib::impl::extract_feature_pixel_values(img, rect, current, initial_, anchors_[c], deltas_[c], features);
            for (std::uint32_t t = 0; t < trees_; ++t) {
                const std::size_t tree = std::size_t(c) * trees_ + t;
                const std::uint32_t* idx1 = idx1_ + tree * splits_;
                const std::uint32_t* idx2 = idx2_ + tree * splits_;
                const float* thresh = thresh_ + tree * splits_;
                // dlib's regression_tree::operator(): a complete binary tree stored breadth first.
                std::size_t i = 0;
                while (i < splits_)
                    i = features[idx1[i]] - features[idx2[i]] > thresh[i] ? 2 * i + 1 : 2 * i + 2;
                leaf[t] = leaves_ + (tree * (splits_ + 1) + (i - splits_)) * n;
            }
            for (std::uint32_t t = 0; t < trees_; ++t) {
                if (t + kLeafPrefetch < trees_)
                    prefetch(leaf[t + kLeafPrefetch], n);
                const float* l = leaf[t];
                for (std::size_t k = 0; k < n; ++k)
                    sum[k] += l[k];
            }
        }
        const dlib::point_transform_affine toImage = dlib::impl::unnormalizing_tform(rect);
        std::vector<dlib::point> parts(n / 2);
        for (unsigned long i = 0; i < parts.size(); ++i)
            parts[i] = toImage(dlib::impl::location(current, i));
        return dlib::full_object_detection(rect, parts);
    }

private:
    MappedShapePredictor() = default;

    /// How many trees ahead a leaf is fetched: enough to cover a read from memory.
    static constexpr std::uint32_t kLeafPrefetch = 8;
    /// Asks for the `count` floats at `p` to be brought into the cache.
    static void prefetch(const float* p, std::size_t count)
    {
        const char* begin = reinterpret_cast<const char*>(p);
        const char* end = reinterpret_cast<const char*>(p + count);
        for (const char* line = begin; line < end; line += 64)
            __builtin_prefetch(line);
        __builtin_prefetch(end - 1);
    }

    void* map_ = nullptr;
    std::size_t length_ = 0;
    std::uint32_t cascades_ = 0, trees_ = 0, splits_ = 0;
    dlib::matrix<float, 0, 1> initial_;
    std::vector<std::vector<unsigned long>> anchors_;        // small: copied into dlib's types
    std::vector<std::vector<dlib::vector<float, 2>>> deltas_;
    const std::uint32_t* idx1_ = nullptr; // [cascade][tree][split], in the mapping
    const std::uint32_t* idx2_ = nullptr;
    const float* thresh_ = nullptr;
    const float* leaves_ = nullptr;       // [cascade][tree][leaf][coordinate], in the mapping
};

} // namespace coart::face_detail
