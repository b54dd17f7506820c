#pragma once
// OpenFaceCsv — muscle curves under OpenFace 2.x FeatureExtraction's column names, so scripts written for
// OpenFace's CSV (pandas, R's openFaceR, FACSvatar) read CoArt's output (`coart analyze --columns openface`):
//
//   frame, face_id, timestamp, confidence, success, AU01_r, AU02_r, …, AU01_c, AU02_c, …
//
// with OpenFace's ", " separator (comma and space, in the header and the rows) and its numbering (frame counts
// from 1). Each FACS action unit with a template muscle behind it gets an intensity column `AUxx_r` on OpenFace's
// 0–5 scale (5 × the muscle level) and, optionally, a presence column `AUxx_c` (1 when the level reaches a
// threshold). Where several muscles map to one AU (left and right sides, §3's paired groups) the AU takes the
// strongest of them. The muscle → AU table is in docs/curves-format.md. Only the AU columns exist: CoArt has no
// gaze, pose or landmark output for the other OpenFace columns.
#include "core/analyze/Curves.h"

#include <filesystem>
#include <string>
#include <vector>

namespace coart {

/// One FACS action unit and the template muscles (by name) whose actuation it is.
struct FacsActionUnit {
    int number = 0;                   ///< e.g. 12 for AU12, the lip corner puller
    std::string name;                 ///< FACS name, e.g. "lip corner puller"
    std::vector<std::string> muscles; ///< template muscle names; the AU is the maximum of their levels
};

/// The muscle → AU table for the default template's muscle names (DESIGN.md's 16 groups), in AU order.
const std::vector<FacsActionUnit>& facsActionUnits();

/// One AU column of a template: the AU and the indices of the template muscles behind it (non-empty).
struct OpenFaceColumn {
    int number = 0;
    std::vector<int> muscles;
    std::string label() const; ///< "AU01", "AU12", …
};

/// The AUs of `facsActionUnits()` that have at least one muscle in `t`, in AU order (as OpenFace sorts them).
std::vector<OpenFaceColumn> openFaceColumns(const FaceTemplate& t);

struct OpenFaceCsvOptions {
    bool presence = true;            ///< write the AUxx_c columns
    double presenceThreshold = 0.2;  ///< a muscle level (0..1) at or above which the AU is present
};

/// The CSV text. `confidence` is the mean of the regions' confidences when the face was found, 0 when lost;
/// `success` is 1 when the face was found.
std::string curvesToOpenFaceCsv(const FaceTemplate& t, const std::vector<CurveFrame>& frames,
                                const OpenFaceCsvOptions& options = {});

/// Writes the CSV (atomically) to `path`, which must end in .csv; throws coart::Error naming the file, or when
/// the template has no muscle with an AU (there would be no curve columns at all).
void writeOpenFaceCsvFile(const std::filesystem::path& path, const FaceTemplate& t,
                          const std::vector<CurveFrame>& frames, const OpenFaceCsvOptions& options = {});

} // namespace coart
