#pragma once
// Character — a 2D character of paper §6: a neutral face image plus, per co-articulation region, the region's
// placement and mask on the character, the artist's discretisation (states per muscle) and one reconstruction
// sample per state. State 0 of every muscle is the neutral face itself, so samples exist for states 1..n.
#include <opencv2/core.hpp>

#include <string>
#include <vector>

namespace coart {

/// Where a state sample came from (kept with it in the project, shown in the studio).
struct SampleProvenance {
    enum class Kind { File, Clip, Generated } kind = Kind::File;
    std::string file;   ///< File: the source file name (PNG or SVG)
    long long clip = 0; ///< Clip: the project's clip id …
    int frame = 0;      ///< … and the frame it was extracted from
};

struct StateSample {
    int muscle = 0;      ///< template muscle index
    int state = 1;       ///< 1..states of that muscle
    cv::Mat image;       ///< CV_8UC4 (BGRA), the size of the region's placement
    SampleProvenance provenance;
};

struct CharacterRegion {
    std::string name;          ///< the template region it renders
    cv::Rect placement;        ///< the element's rectangle on the neutral image
    cv::Mat1b mask;            ///< placement-sized, 255 inside
    std::vector<int> muscles;  ///< template muscle indices of the region
    std::vector<int> states;   ///< states per muscle (not counting neutral), parallel to muscles
    std::vector<StateSample> samples;
};

struct Character {
    std::string name;
    cv::Mat neutral;              ///< CV_8UC4 (BGRA) neutral face
    int featherPixels = 10;       ///< alpha ramp width at mask boundaries (§6: 10 pixels)
    std::vector<CharacterRegion> regions;
};

} // namespace coart
