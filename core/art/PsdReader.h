#pragma once
// PSD and PSB (Photoshop's large document format) reading, the studio's own (docs/layered-art.md): the header,
// the colour mode data (an indexed file's palette), the image resources (only the transparent index and whether
// the merged image is real are used; any block is skipped by its length, a malformed one ends the section
// without refusing the file), the layer records with their channels, masks, Unicode names and group markers
// (also inside the 'Lr16' / 'Lr32' / 'Layr' blocks where 16- and 32-bit files keep their layers), and the
// merged image. PsdChannelDecoder.h decodes raw, PackBits, ZIP and ZIP-with-prediction channels at 1, 8, 16 and
// 32 bits; PsdColour.h turns RGB, grayscale, duotone, bitmap, indexed and CMYK into BGRA.
//
// Each layer's alpha is its transparency channel (-1) x its layer mask (-2, the mask's default colour outside
// the mask's rectangle; a disabled mask is ignored; -3, the "real" mask, instead when the layer also has a vector
// mask) x its opacity x its fill opacity. Groups ('lsct' / 'lsdk'
// section dividers) become the layer's groups, so a layer's path is "group/sub/name"; a hidden group hides what
// is inside it (Layer::visible) but hidden layers are read like the others. Empty layers (no pixels) are left
// out, as are adjustment layers' and groups' own records.
//
// Hostile input: the file is read whole (its size checked against LayeredLimits first) and every length is
// checked against the section holding it before anything is decoded; canvas, layer and mask sizes are checked
// against the limits before a pixel is allocated, and decoding allocates only what the compressed bytes can fill.
#include "core/art/LayeredImage.h"

namespace coart {

/// Reads every layer and the merged image of a PSD or PSB `file`; a flattened file without layers gives its
/// merged image as one layer named "background". Throws coart::Error naming the file and what is wrong (a
/// truncated section, a bad signature, an unsupported depth or colour mode …); StepCancelled when `progress`
/// asks to stop.
LayeredImage readPsd(const std::filesystem::path& file, const LayeredLimits& limits = {},
                     const StepProgress& progress = {});

} // namespace coart
