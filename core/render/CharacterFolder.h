#pragma once
// Loading a character folder: `NAME/manifest.json` plus its art (format: docs/character-format.md). Core does not
// link Qt, so SVG art is rasterised through a callback the caller supplies (the ui layer's QtSvg rasteriser in
// the CLI and the studio); PNG art is decoded here.
#include "core/model/FaceTemplate.h"
#include "core/render/Character.h"

#include <opencv2/core.hpp>

#include <cstdint>
#include <filesystem>
#include <functional>
#include <string>

namespace coart {

/// Renders SVG source text at exactly `size` pixels into a CV_8UC4 (BGRA, straight alpha) image. Returns an empty
/// Mat (or throws) when the text is not a valid SVG document.
using SvgRasteriser = std::function<cv::Mat(const std::string& svg, cv::Size size)>;

/// Reads one art file (recognised by content: PNG signature or an <svg> element) at `size`, as BGRA.
/// `what` names the image in errors ("character "pip", region "nose", muscle "…" state 2"). Throws coart::Error
/// for a missing or unreadable file, a corrupt PNG or SVG, an SVG without a rasteriser, or a PNG of another size.
cv::Mat loadArtImage(const std::filesystem::path& file, cv::Size size, const SvgRasteriser& svg,
                     const std::string& what);

/// The longest side a PNG of art may have (checked in its header before it is decoded).
constexpr std::uint32_t kMaxArtSide = 8192;

/// Reads one art file at its own size as BGRA: a PNG as it is (refused before decoding when a side exceeds
/// kMaxArtSide), an SVG rendered at `svgSize` (SVG has no pixel size of its own; a character's art is drawn at
/// its canvas). Errors as loadArtImage.
cv::Mat loadArt(const std::filesystem::path& file, cv::Size svgSize, const SvgRasteriser& svg, const std::string& what);

/// Loads and validates `dir/manifest.json` against the template (muscle and region names): the neutral image at
/// the canvas size, each region's placement and mask (polygon in canvas pixels, or a placement-sized PNG), and
/// one sample per state. Errors name the character, region, muscle and state (and the file).
Character loadCharacterFolder(const std::filesystem::path& dir, const SvgRasteriser& svg,
                              const FaceTemplate& faceTemplate);
/// The same against defaultTemplate().
Character loadCharacterFolder(const std::filesystem::path& dir, const SvgRasteriser& svg);

/// Writes `character` as a folder loadCharacterFolder reads back pixel for pixel: manifest.json, neutral.png,
/// masks/REGION.png and states/REGION/MUSCLE-K.png (all PNG, so extracted video characters can be bundled or
/// edited by an artist). Muscle names come from the template. Creates `dir`; throws coart::Error naming the
/// file that cannot be written.
void saveCharacterFolder(const Character& character, const FaceTemplate& faceTemplate,
                         const std::filesystem::path& dir);

} // namespace coart
