#pragma once
// FaceTemplate — the muscles, training gestures and co-articulation regions (CRs) of the CoArt method as plain,
// editable data (paper §3, Fig. 2–3; our reading of the missing Fig. 2 table is in ../shared/DESIGN.md).
//
// A muscle group is indexed by its position in `muscles` (the paper's numbering). A gesture names the muscles it
// actuates in training. A region is a non-empty set of muscles whose regions of influence intersect, with a mask
// in the canonical face frame (a polygon in normalised coordinates, or an explicit mask image proposed by ROI
// extraction or painted in the studio).
#include <opencv2/core.hpp>

#include <string>
#include <vector>

namespace coart {

struct MuscleGroup {
    std::string name;   ///< unique, e.g. "zygomaticus-major-left"
    std::string effect; ///< what the artist sees, e.g. "smile: corners up and out"
};

struct Gesture {
    std::string name;         ///< unique, e.g. "smile"
    std::string instruction;  ///< what the training wizard tells the actor
    std::vector<int> muscles; ///< muscle indices the gesture actuates (paper Fig. 3)
};

struct Region {
    std::string name;                  ///< unique, e.g. "mouth-left"
    std::vector<int> muscles;          ///< muscle indices acting on the region, non-empty
    std::vector<cv::Point2d> polygon;  ///< outline in normalised canonical coordinates (used when mask is empty)
    cv::Mat1b mask;                    ///< explicit mask in the canonical frame (255 inside), overrides polygon
};

struct FaceTemplate {
    std::string name = "default";
    cv::Size canonicalSize;            ///< the canonical frame the masks refer to
    std::vector<MuscleGroup> muscles;
    std::vector<Gesture> gestures;
    std::vector<Region> regions;

    int muscleIndex(const std::string& name) const;  ///< -1 when absent
    int gestureIndex(const std::string& name) const; ///< -1 when absent
    int regionIndex(const std::string& name) const;  ///< -1 when absent
    /// The region a muscle belongs to (-1 when none). Each muscle is in at most one region.
    int regionOfMuscle(int muscle) const;
};

/// The default template of DESIGN.md: 16 muscle groups, the 9 gestures of the paper's Fig. 3, 9 regions.
FaceTemplate defaultTemplate();

/// The muscles that open the mouth, by the default template's names (DESIGN.md): the lips parting
/// (`lips-apart`, `lips-apart-left`, …) and the jaw dropping (`jaw-drop`). What the voice raises (core/analyze/
/// VoiceMouth) and what a clip frame's mouth opening is read from (core/render/VideoSamples).
bool isLipsApartMuscle(const std::string& name);
bool isJawDropMuscle(const std::string& name);

/// Throws coart::Error naming the first problem: no muscles, duplicate names, a name outside letters, digits and
/// - _ . + (names become CSV headers and OSC addresses), an unknown muscle index in a
/// gesture or region, an empty region, a muscle in two regions, a polygon with fewer than 3 points or outside
/// the frame, a mask of the wrong size or an empty mask.
void validateTemplate(const FaceTemplate& t);

} // namespace coart
