#pragma once
// ActorModel — everything training learns about one actor and analysis needs to reproduce it: the template with
// the masks actually used, the normalisation settings (aligner, lighting, canonical size) and one RegionModel per
// region. Stored in the project file as versioned blobs (db/), produced by core/train, consumed by core/analyze.
#include "core/model/FaceTemplate.h"
#include "core/model/MouthCalibration.h"
#include "core/model/RegionModel.h"

#include <nlohmann/json.hpp>

#include <string>
#include <vector>

namespace coart {

struct NormalisationSettings {
    std::string aligner = "landmarks"; ///< "landmarks" | "markers" (core/face)
    std::string lighting = "dog";       ///< "laplacian" | "log" | "dog" | "none" (core/face)
    /// Markers aligner only: "affine" (default; absorbs a turned head's foreshortening, which a similarity leaves
    /// in the canonical image as false motion) | "similarity" (core/face/MarkerAligner.h).
    std::string markerTransform = "affine";
    /// The aligner's transform was One Euro filtered over time (core/face/FaceAligner.h smoothsByDefault(): not
    /// for markers, whose filter lag is misregistration, yes for landmarks). Analysis repeats what training did.
    bool smoothTransform = true;
    /// Landmarks aligner: the mean neutral canonical face (CV_8UC1) every frame is registered onto
    /// (core/face/NeutralReference.h); empty when training did not refine.
    cv::Mat reference;
    cv::Size canonicalSize{160, 200};   ///< the canonical face frame
};

struct ActorModel {
    std::string actor;
    FaceTemplate faceTemplate;          ///< regions and masks as trained (may refine the project's template)
    NormalisationSettings normalisation;
    BasisKind basis = BasisKind::Ica;
    nlohmann::json trainingParameters;  ///< every option training used (for reproduction and the report)
    nlohmann::json report;              ///< the training report (per-region components, accuracy, ranges)
    std::vector<RegionModel> regions;   ///< parallel to faceTemplate.regions
    /// Region masks proposed from the actor's own difference images (§3), for the studio to review and merge;
    /// empty regions when no proposal was made. Training uses faceTemplate, which may be this proposal.
    FaceTemplate proposedTemplate;
    /// Landmarks aligner: the actor's inner-lip opening at rest and at the full actuation of each muscle that opens
    /// the mouth, calibrated in training; analysis reads those muscles from it (core/analyze/OpeningFusion.h).
    /// Empty for the markers aligner and for models trained before issue 28's "lips follow the lips".
    MouthCalibration mouthCalibration;
};

} // namespace coart
