#pragma once
// PredictorCache — dlib's 68-point shape predictor kept as flat arrays in the user's cache folder, so a process
// starts in a few tens of milliseconds instead of the ≈0.5 s dlib's own parser takes over the 99 MB .dat file
// (it decodes 25 million floats one portable-encoded number at a time; the cache is the same numbers, raw).
//
// Private to core/face: only FaceLandmarker.cpp includes it (with PredictorCache.cpp, the only files that see dlib).
// The cache holds exactly the members dlib's deserialize() fills, so a predictor read from it is the same
// predictor, fit for fit. A cache is keyed by the model file's path, size and modification time: a changed
// model is parsed again and the cache rewritten; a cache that is missing, truncated, of another format version or
// of another model is ignored.
#include <filesystem>
#include <string>

namespace dlib {
class shape_predictor;
}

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

/// Fills `out` from the cache `file` when it exists and was made from `key`'s model; false otherwise (`out` is
/// then unspecified). Never throws for a bad cache: it is only a cache.
bool readPredictorCache(const std::filesystem::path& file, const PredictorKey& key, dlib::shape_predictor& out);

/// Writes `predictor` as the cache `file` of `key`'s model (to a temporary name, then renamed, so a concurrent
/// reader never sees half of it); false when the folder cannot be written, which is no error for the caller.
bool writePredictorCache(const std::filesystem::path& file, const PredictorKey& key, const dlib::shape_predictor& predictor);

} // namespace coart::face_detail
