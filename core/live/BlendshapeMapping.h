#pragma once
// BlendshapeMapping — how the muscle vector drives a blendshape rig (the paper's abstract: the muscle vector "may
// be used to drive any similarly parameterized 3D facial model"). Each template muscle maps to a list of weighted
// blendshapes; a blendshape's value is Σ weight · level over the muscles that name it, clamped to [0,1].
// Plain, editable data: read and written as JSON by BlendshapeMappingJson.h (format in docs/live-output.md).
#include "core/model/FaceTemplate.h"

#include <string>
#include <vector>

namespace coart {

struct BlendshapeTarget {
    std::string blendshape; ///< the rig's blendshape (VRM clip / ARKit) name, e.g. "mouthSmileLeft"
    double weight = 1;      ///< in [-1, 1]: how much of the blendshape a fully actuated muscle drives
};

struct MuscleBlendshapes {
    std::string muscle;                   ///< a template muscle name
    std::vector<BlendshapeTarget> targets; ///< may be empty: the muscle drives nothing
};

struct BlendshapeMapping {
    std::vector<MuscleBlendshapes> muscles; ///< in the file's order; muscles not listed drive nothing
};

/// The default mapping of defaultTemplate()'s 16 muscles to ARKit blendshape names (the names VRM "perfect
/// sync" avatars and VMC receivers such as VSeeFace use). ARKit's Left/Right are the actor's own sides, and
/// the template's image-left is the actor's right (CanonicalFace.h), so "-left" muscles drive "…Right" shapes.
BlendshapeMapping defaultBlendshapeMapping();

/// The default mapping for any template: the default entries of the muscles `t` has (matched by name), in
/// `t`'s muscle order, and an empty list for each of its muscles without one, ready for a user to fill in.
BlendshapeMapping defaultBlendshapeMapping(const FaceTemplate& t);

/// Throws coart::Error "<source>: …" naming the bad entry: a muscle the template lacks, a muscle listed twice,
/// an empty blendshape name, a blendshape listed twice for one muscle, a weight outside [-1, 1] or not finite.
void validateBlendshapeMapping(const BlendshapeMapping& mapping, const FaceTemplate& t, const std::string& source);

/// A mapping bound to a template's muscle indices, for evaluating every frame without name look-ups.
class BlendshapeEvaluator {
public:
    /// Validates (see validateBlendshapeMapping) and resolves muscle names to indices.
    BlendshapeEvaluator(const BlendshapeMapping& mapping, const FaceTemplate& t,
                        const std::string& source = "blendshape mapping");

    /// The blendshapes in output order: the order in which the mapping first names them.
    const std::vector<std::string>& names() const { return names_; }

    /// One value per names() entry: Σ weight · level, clamped to [0,1]. `levels` has one value per template
    /// muscle (a FrameAnalysis's levels); a non-finite level counts as 0. Throws coart::Error on a wrong length.
    std::vector<double> evaluate(const std::vector<double>& levels) const;

private:
    struct Term {
        int muscle;
        double weight;
    };
    std::size_t muscleCount_ = 0;
    std::vector<std::string> names_;
    std::vector<std::vector<Term>> terms_; // per blendshape
};

} // namespace coart
