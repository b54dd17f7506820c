#pragma once
// PsdColour — a PSD's colour modes brought to the BGRA the rest of the studio draws with. Photoshop's own
// conversions go through ICC profiles; this is the plain, documented arithmetic (docs/layered-art.md) that keeps
// a character's colours close enough to draw over:
//   RGB            as stored
//   grayscale      (and duotone, whose pixels Photoshop stores as grey) grey into B, G and R
//   bitmap         1-bit pixels: set bits black, clear white
//   indexed        through the colour mode data's 256-entry palette; the transparent index (image resource
//                  1047) gets alpha 0
//   CMYK           naive: R = (1 - C)(1 - K), G = (1 - M)(1 - K), B = (1 - Y)(1 - K). A PSD stores CMYK
//                  inverted (255 = no ink), so with stored values c, m, y, k: R = c x k / 255, rounded.
// Lab and multichannel are refused by name.
#include <opencv2/core.hpp>

#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace coart::psd {

/// The header's colour mode field.
enum ColourMode : int { Bitmap = 0, Grayscale = 1, Indexed = 2, Rgb = 3, Cmyk = 4, Multichannel = 7, Duotone = 8, Lab = 9 };

/// How many colour channels (ids 0…n-1) `mode` has; 0 when the studio does not read it.
int colourChannels(int mode);
/// "RGB", "CMYK", … ("mode 5" for an unknown one).
std::string colourModeName(int mode);

struct Palette {
    std::array<std::array<std::uint8_t, 3>, 256> rgb{}; ///< entry → R, G, B
    int transparent = -1;                              ///< the transparent entry, -1 for none
};

/// The BGRA image (alpha 255, or 0 at the transparent index) of `planes`, the 8-bit colour channels 0…n-1 of
/// `mode` (colourChannels(mode) of them, all one size).
cv::Mat bgraOf(int mode, const std::vector<cv::Mat>& planes, const Palette& palette);

} // namespace coart::psd
