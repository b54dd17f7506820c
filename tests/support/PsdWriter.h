#pragma once
// PsdWriter — PSD and PSB files written byte by byte for the tests of core/art's reader (tests/test_psd.cpp)
// and the fuzz seeds (fuzz/LayeredSeeds.cpp), after Adobe's "Photoshop File Formats Specification": any depth,
// colour mode and compression, layer groups as Photoshop stores them ('lsct' section dividers), Unicode names
// ('luni'), masks, opacity, fill, the layers of 16- and 32-bit files in an 'Lr16' / 'Lr32' block, resources the
// reader must skip. Its encoders (PackBits, ZIP, ZIP with prediction) are written from the specification here,
// apart from the reader's decoders, so that a test compares two independent readings of the format.
#include <opencv2/core.hpp>

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace coart::test {

/// One channel's samples, row-major, in the file's units: 0..255 (8-bit), 0..65535 (16-bit), a float (32-bit),
/// 0 or 1 (1-bit: 1 is a set bit, black).
struct PsdPlane {
    int id = 0; ///< 0.. colour channels, -1 transparency, -2 the layer mask
    std::vector<double> samples;
};

struct PsdLayerSpec {
    enum class Kind { Pixels, Group, GroupEnd } kind = Kind::Pixels; ///< Group: the group's own record (its name)
    std::string name;
    cv::Rect rect;                    ///< on the canvas (Pixels); the size of each plane but the mask
    std::vector<PsdPlane> channels;   ///< the mask plane (-2) is maskRect's size
    int opacity = 255, fill = 255;    ///< fill: written as an 'iOpa' block when not 255
    bool hidden = false;
    bool unicodeName = true;          ///< also a 'luni' block; the Pascal name is then "legacy"
    std::optional<cv::Rect> maskRect; ///< with a -2 plane
    int maskDefault = 0;
    bool maskDisabled = false;
    bool maskParameters = false;          ///< a user mask feather among the mask data, for the reader to skip
    std::optional<cv::Rect> realMaskRect; ///< with a -3 plane: the "real" mask beside a vector mask
    int realMaskDefault = 0;
};

struct PsdSpec {
    int version = 1;  ///< 1 PSD, 2 PSB
    int depth = 8;
    int mode = 3;     ///< the header's colour mode (3 RGB, 1 grayscale, 2 indexed, 4 CMYK, 0 bitmap)
    cv::Size canvas;
    int compression = 1;           ///< of every channel and the merged image
    std::vector<PsdLayerSpec> layers; ///< as stored: bottom first; a group is GroupEnd, its layers, Group
    std::vector<PsdPlane> merged;  ///< the merged image's channels (their number is the header's)
    std::vector<std::uint8_t> palette; ///< indexed: 768 bytes (reds, greens, blues)
    int transparentIndex = -1;     ///< image resource 1047
    std::optional<bool> realMerged; ///< image resource 1057's hasRealMergedData
    bool negativeLayerCount = false; ///< the merged image's first extra channel is its transparency
    bool layersInBlock = false;   ///< the layers in an 'Lr16' (16-bit), 'Lr32' (32-bit) or 'Layr' block
    bool oddResource = true;      ///< an unknown image resource with a name and an odd length, to be skipped
};

/// The file's bytes.
std::vector<std::uint8_t> psdBytes(const PsdSpec& spec);
void writePsdFile(const std::filesystem::path& file, const PsdSpec& spec);

/// A pixel layer, a group's record, a group's end marker.
PsdLayerSpec pixelLayer(const std::string& name, cv::Rect rect, std::vector<PsdPlane> channels);
PsdLayerSpec groupRecord(const std::string& name, bool hidden = false);
PsdLayerSpec groupEnd();

/// `size` samples of one value.
PsdPlane flatPlane(int id, cv::Size size, double value);

} // namespace coart::test
