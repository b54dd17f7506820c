#pragma once
// LayeredImage — what an artist's layered file holds once read (OpenRaster, PSD): the canvas size and every
// pixel layer with its group path, name, offset, pixels and visibility. The readers (OpenRasterReader.h,
// PsdReader.h) treat the file as hostile and cap what it may declare (LayeredLimits) before allocating;
// LayerMapping.h turns the layers into a character by their names.
#include "core/StepProgress.h"

#include <opencv2/core.hpp>

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace coart {

struct Layer {
    std::vector<std::string> groups; ///< enclosing groups, outermost first (empty at the top level)
    std::string name;                ///< the layer's own name as the file gives it
    cv::Point offset;                ///< top-left corner on the canvas (may lie outside it)
    cv::Mat image;                   ///< CV_8UC4 (BGRA), the layer's own size; its opacity is in the alpha
    bool visible = true;             ///< the layer and every enclosing group are visible in the file

    /// Groups and name joined by '/', e.g. "mouth-left/zygomaticus-major-left/2".
    std::string path() const;
};

struct LayeredImage {
    std::string file;          ///< where it was read from, for messages
    cv::Size canvas;           ///< the document's size
    std::vector<Layer> layers; ///< in the file's order, top of the stack first
    /// The composite the file stores beside its layers (a PSD's merged image data, an OpenRaster file's
    /// mergedimage.png), CV_8UC4 of the canvas size; empty when the file has none (a PSD saved without
    /// "Maximize Compatibility", an OpenRaster file without it or with one of another size).
    cv::Mat merged;
};

/// The layer on a transparent canvas of `canvas` size at its offset (the parts outside the canvas cut away):
/// art of the canvas size, as a state slot takes it.
cv::Mat layerOnCanvas(const Layer& layer, cv::Size canvas);

/// What a layered file may declare before it is refused, checked before anything is decoded. The defaults take
/// any real drawing of a character (Krita's 8K canvas is 8192x8192) and refuse a bomb.
struct LayeredLimits {
    int maxSide = 8192;                                 ///< canvas or layer width or height
    std::int64_t maxPixels = std::int64_t(64) << 20;    ///< one canvas or layer, width x height
    int maxLayers = 512;
    std::int64_t maxFileBytes = std::int64_t(1) << 30;  ///< the file, and all layers' pixels together (bytes)
};

/// Why a canvas or layer of `size` is refused ("is 0x12, empty", "is 9000x9000, larger than …"); "" when it fits.
std::string layerSizeProblem(cv::Size size, const LayeredLimits& limits);
/// Throws coart::Error naming `file` and `what` when `size` is empty or over `limits`.
void checkLayerSize(cv::Size size, const LayeredLimits& limits, const std::string& file, const std::string& what);

/// Reads an OpenRaster or a PSD file, recognised by its content (a zip whose `mimetype` is image/openraster, or
/// the "8BPS" signature), not by its extension. `progress` sees layers read out of the total. Throws coart::Error
/// naming the file and the problem; StepCancelled when `progress` asks to stop.
LayeredImage readLayeredFile(const std::filesystem::path& file, const LayeredLimits& limits = {},
                             const StepProgress& progress = {});

} // namespace coart
