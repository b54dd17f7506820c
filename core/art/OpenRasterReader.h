#pragma once
// OpenRaster (.ora) reading — the layered format of Krita, GIMP and MyPaint (https://www.openraster.org): a zip
// whose first entry `mimetype` says "image/openraster", a `stack.xml` describing the layer stack (nested
// <stack> groups of <layer src="data/….png" x= y= visibility= opacity=>) and one PNG per layer.
//
// The file is hostile until proven otherwise: the zip goes through core/io/ZipArchive's reader (safe entry names,
// entry count and sizes capped before inflating), stack.xml through expat with any DOCTYPE refused (so no entity
// can expand), every `src` must be a plain relative entry name of the archive, and every PNG's declared size is
// checked against the limits from its header before it is decoded.
#include "core/art/LayeredImage.h"

namespace coart {

/// Reads every pixel layer of `file` (text and filter elements are skipped). Throws coart::Error naming the file,
/// the entry or stack.xml's line, and the problem; StepCancelled when `progress` (layers read out of the total)
/// asks to stop.
LayeredImage readOpenRaster(const std::filesystem::path& file, const LayeredLimits& limits = {},
                            const StepProgress& progress = {});

} // namespace coart
