#pragma once
// Training an actor (paper §5): the clips of a session, already aligned and lighting-normalised into canonical
// frames → per region the neutral samples and the bounded gesture of every muscle (and pseudo-muscle) acting on
// it → one RegionModel per region → an ActorModel, with a training report that includes a cross-validated
// accuracy over the training frames.
#include "core/model/ActorModel.h"
#include "core/train/BoundedGesture.h"
#include "core/train/RoiProposal.h"
#include "core/train/SignatureBasis.h"

#include <nlohmann/json.hpp>
#include <opencv2/core.hpp>

#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace coart {

/// One clip of a training session in canonical form.
struct TrainingClip {
    std::string name;            ///< for messages and the report
    std::string gesture;         ///< "neutral", a template gesture, or a co-articulation gesture's name
    std::vector<int> muscles;    ///< muscles the clip actuates (empty for neutral)
    std::vector<cv::Mat> frames; ///< lighting-normalised canonical frames, CV_32FC1 of the template's size
    std::vector<bool> found;     ///< per frame: the aligner found the face (empty: all found)
    std::vector<cv::Mat> canonical; ///< optional: the 8-bit canonical frames before lighting (for video characters)
    std::optional<FrameRange> range; ///< a bounded range given by the user or the manifest (overrides detection)
    /// Optional, per frame: the landmarks' inner-lip opening (core/face/MouthOpening.h; NaN where not measured).
    /// Empty with the markers aligner; with it, training calibrates the mouth (core/train/OpeningCalibration.h).
    std::vector<double> mouthOpening;
};

struct ActorTrainingOptions {
    BasisOptions basis;
    BoundedGestureOptions bounded;
    NormalisationSettings normalisation; ///< recorded in the model; the frames must already be normalised so
    int crossValidationFolds = 5;        ///< 0: no cross-validated report
    bool compareBases = false;           ///< also cross-validate the other basis (ICA vs PCA) for the report
    bool proposeRegions = true;          ///< propose region masks from the actor's difference images (§3)
    bool useProposedRegions = false;     ///< train on the proposed masks instead of the template's
    /// The gesture clips that do not actuate a region show it at rest under the session's pose, light and the
    /// other regions' motion: use them with the neutral clip for that region's gate and noise whitening.
    bool restFromOtherGestures = true;
    RoiProposalOptions roi;
};

/// Progress: fraction in [0,1] and a stage name; return false to cancel (training then throws coart::Error
/// "training cancelled" and nothing is produced).
using TrainingProgress = std::function<bool(double fraction, const std::string& stage)>;

/// The ROI proposal of §3 from a session's clips: the neutral clip's frames against each gesture clip's peak (its
/// frame farthest from the neutral mean and that frame's neighbours). What training does when proposeRegions is
/// set, and what the wizard's Regions page shows before training. Throws coart::Error as proposeRegions does.
RoiProposal proposeRegionsFromClips(const FaceTemplate& t, const std::vector<TrainingClip>& clips,
                                    const RoiProposalOptions& options = {});

/// A region that no clip of the session actuates is left untrained (RegionModel::trained() false, always
/// neutral in analysis) and listed in the report's "untrained_regions" with its "missing_muscles".
/// Throws coart::Error naming the clip or region: no neutral clip, no gesture clip, a clip with no usable frames
/// or frames of the wrong size/type, a gesture clip without motion, or a failed basis.
ActorModel trainActor(const std::string& actor, const FaceTemplate& faceTemplate,
                      const std::vector<TrainingClip>& clips, const ActorTrainingOptions& options = {},
                      const TrainingProgress& progress = {});

} // namespace coart
