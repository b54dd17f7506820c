#pragma once
// PSD (Photoshop) reading through ImageMagick's Magick++ (Debian's libmagick++-6.q16), which exposes a PSD's
// layers as an image list with their page offsets, names ("label") and visibility. This header and its .cpp are
// the only place that sees Magick++.
//
// Hostile input: before ImageMagick sees a byte, the header (signature, version, canvas size) and the layer
// count are read by hand and checked against the limits, so a declared bomb is refused with a precise message
// and a truncated section is named; ImageMagick then runs under resource limits (width, height, area from
// LayeredLimits; memory, map and disk capped) so a lying layer record cannot make it allocate past them, and any
// warning or error it reports refuses the file (a truncated PSD reads with "corrupt image" warnings).
//
// ImageMagick 6 does not expose PSD layer groups (its reader drops the group markers): in a PSD the layer's own
// name carries the path ("mouth-left/zygomaticus-major-left/2"), as docs/layered-art.md says.
#include "core/art/LayeredImage.h"

namespace coart {

/// Reads every layer of a PSD (or PSB) `file`; a flattened PSD without a layer section gives its one image as
/// a layer named "background". Throws coart::Error naming the file and the problem (including ImageMagick's own
/// message, e.g. when /etc/ImageMagick-6/policy.xml forbids the PSD coder); StepCancelled when `progress` asks
/// to stop.
LayeredImage readPsd(const std::filesystem::path& file, const LayeredLimits& limits = {},
                     const StepProgress& progress = {});

} // namespace coart
