#pragma once
// alignFrames — the whole of `coart align`: every frame of a source through an aligner, the canonical frames
// written as PNGs, one CSV row per frame (docs/align-csv.md) and, if asked, an overlay video showing the
// landmarks or markers and the canonical crop. The studio's alignment preview draws with drawAlignOverlay.
#include "core/face/FaceAligner.h"
#include "core/io/FrameSource.h"

#include <functional>
#include <string>

namespace coart {

struct AlignJobResult {
    int frames = 0;
    int found = 0;    ///< frames where the face (markers) was measured
    int lost = 0;     ///< frames without a usable pose (no PNG written)
    double meanConfidence = 0;
    std::string csvPath;
    std::string previewPath; ///< empty without a preview
};

/// Aligns every frame of `source` and writes into `outDir` (created if needed): canonical/NNNNNN.png (8-bit
/// grey, frame number from 0; none for lost frames), align.csv, and with `preview` preview.avi (MJPG, the
/// source's fps or 30). `progress` (optional) is called after each frame. Throws coart::Error naming the file
/// when something cannot be written.
AlignJobResult alignFrames(FrameSource& source, FaceAligner& aligner, const std::string& outDir, bool preview,
                           const std::function<void(int frame)>& progress = {});

/// `frame` (8-bit grey or BGR) with the aligner's points, the outline of the canonical crop and the crop itself
/// inset at the top-left; the crop is red-framed when the frame was lost, yellow when held. Returns BGR.
cv::Mat drawAlignOverlay(const cv::Mat& frame, const AlignedFace& face);

} // namespace coart
