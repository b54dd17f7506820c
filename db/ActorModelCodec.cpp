#include "db/ActorModelCodec.h"

#include "core/Error.h"
#include "core/io/Base64.h"
#include "core/io/ImageFile.h"
#include "core/io/JsonFields.h"
#include "core/io/PngHeader.h"
#include "core/model/TemplateJson.h"
#include "core/model/TransformSmoothing.h"
#include "db/MatrixBlob.h"


#include <optional>

namespace coart::db {

namespace {

using nlohmann::json;

// Plausibility caps on the document's numbers, checked before any matrix is decoded: a region of the canonical
// frame has at most 4096x4096 pixels; components and states are far fewer.
constexpr long long kMaxDimension = 4096LL * 4096LL;
constexpr long long kMaxComponents = 4096;
constexpr long long kMaxStates = 1 << 20;
constexpr const char* kReferenceBlob = "neutral_reference.png";

std::string inQuotes(const std::string& s) { return "\"" + s + "\""; }

cv::Mat decodeReference(const std::vector<std::uint8_t>& png, cv::Size canonical, const std::string& where)
{
    // The header's size is checked before the decoder runs (core/io/PngHeader.h).
    const std::optional<cv::Size> size = pngSize(png);
    if (!size)
        throw Error(where + ": the neutral reference is not a PNG");
    if (*size != canonical)
        throw Error(where + ": the neutral reference is not an 8-bit grey PNG of the canonical size");
    cv::Mat reference;
    try {
        reference = decodeImage(png, cv::IMREAD_UNCHANGED);
    } catch (const cv::Exception&) {
        reference.release();
    }
    if (reference.type() != CV_8UC1 || reference.size() != canonical)
        throw Error(where + ": the neutral reference is not an 8-bit grey PNG of the canonical size");
    return reference;
}

class Decoder {
public:
    Decoder(const BlobSource& blobs, std::string who) : blobs_(blobs), who_(std::move(who)) {}

    Eigen::MatrixXd matrix(const std::string& name, const std::string& what, MatrixShape shape) const
    {
        return decodeMatrix(blobs_.read(name, what), blobs_.where(name, what), shape);
    }

    RegionModel region(const json& rj, const FaceTemplate& t, std::size_t r) const
    {
        RegionModel rm;
        rm.region = jsonField<std::string>(rj, "name", who_ + ", region " + std::to_string(r));
        const std::string rwho = who_ + ", region " + inQuotes(rm.region);
        if (rm.region != t.regions[r].name)
            throw Error(rwho + ": the template's region " + std::to_string(r) + " is " + inQuotes(t.regions[r].name));
        try {
            rm.basis = basisKindFromName(jsonField<std::string>(rj, "basis", rwho));
        } catch (const Error& e) {
            throw Error(rwho + ": " + e.what());
        }
        const long long d = jsonField<long long>(rj, "dimension", rwho), k = jsonField<long long>(rj, "components", rwho);
        // k = 0: an untrained region (no clip of the session actuated it; RegionModel::trained()).
        if (d <= 0 || d > kMaxDimension || k < 0 || k > kMaxComponents)
            throw Error(rwho + ": implausible size (dimension " + std::to_string(d) + ", components " +
                        std::to_string(k) + ")");
        const json gate = rj.value("gate", json());
        rm.gate = {jsonField<double>(gate, "threshold", rwho + " gate"),
                   jsonField<double>(gate, "neutral_mean", rwho + " gate"),
                   jsonField<double>(gate, "neutral_std", rwho + " gate")};
        const json matrices = rj.value("matrices", json());
        const std::string what = "region " + inQuotes(rm.region);
        const auto named = [&](const char* key) { return jsonField<std::string>(matrices, key, rwho + " matrices"); };
        rm.neutralMean = matrix(named("neutral_mean"), what + " neutral mean", {d, 1});
        rm.B = matrix(named("B"), what + " basis B", {d, k});
        rm.M = matrix(named("M"), what + " matrix M", {k, d});
        rm.gram = matrix(named("gram"), what + " matrix BᵀB", {k, k});
        for (const json& ej : jsonArray(rj, "entries", rwho, k > 0)) {
            SignatureEntry e;
            e.name = jsonField<std::string>(ej, "name", rwho + ", an entry");
            const std::string ewho = rwho + ", entry " + inQuotes(e.name);
            for (const std::string& muscle : jsonField<std::vector<std::string>>(ej, "muscles", ewho)) {
                const int mi = t.muscleIndex(muscle);
                if (mi < 0)
                    throw Error(ewho + ": muscle " + inQuotes(muscle) + " is not in the model's template");
                e.muscles.push_back(mi);
            }
            const long long states = jsonField<long long>(ej, "states", ewho);
            if (states <= 0 || states > kMaxStates)
                throw Error(ewho + ": implausible number of states " + std::to_string(states));
            const std::string ewhat = what + ", entry " + inQuotes(e.name);
            e.phi = matrix(jsonField<std::string>(ej, "phi", ewho), ewhat + " Φ", {k, states});
            e.levels = matrix(jsonField<std::string>(ej, "levels", ewho), ewhat + " levels", {states, 1});
            if (ej.contains("norms") && !ej.at("norms").is_null())
                e.norms = matrix(jsonField<std::string>(ej, "norms", ewho), ewhat + " norms", {states, 1});
            rm.entries.push_back(std::move(e));
        }
        try {
            validateRegionModel(rm);
        } catch (const Error& e) {
            throw Error(who_ + ": " + e.what());
        }
        return rm;
    }

    // The mouth's calibration (issue 28), optional: absent, the model has none and analysis keeps the
    // appearance-only levels, as for every model trained before it existed.
    MouthCalibration mouthCalibration(const json& mj, const FaceTemplate& t) const
    {
        MouthCalibration c;
        if (!mj.contains("mouth_opening") || mj.at("mouth_opening").is_null())
            return c;
        const json& oj = mj.at("mouth_opening");
        const std::string owho = who_ + ", mouth opening";
        c.rest = jsonField<double>(oj, "rest", owho);
        c.noise = jsonField<double>(oj, "noise", owho);
        for (const json& e : jsonArray(oj, "muscles", owho, true)) {
            const std::string name = jsonField<std::string>(e, "muscle", owho);
            const int m = t.muscleIndex(name);
            if (m < 0 || !(isLipsApartMuscle(name) || isJawDropMuscle(name)))
                throw Error(owho + ": " + inQuotes(name) + " is not a muscle of the template that opens the mouth");
            c.muscles.push_back({m, jsonField<double>(e, "full", owho + ", muscle " + inQuotes(name))});
        }
        if (oj.contains("explained"))
            for (const json& e : jsonArray(oj, "explained", owho, false)) {
                const std::string name = jsonField<std::string>(e, "muscle", owho);
                const int m = t.muscleIndex(name);
                if (m < 0 || isLipsApartMuscle(name) || isJawDropMuscle(name))
                    throw Error(owho + ": " + inQuotes(name) + " cannot explain the opening (unknown, or it opens the mouth)");
                c.explained.push_back({m, jsonField<double>(e, "full", owho + ", explained by " + inQuotes(name))});
            }
        validateMouthCalibration(c, static_cast<int>(t.muscles.size()), owho);
        return c;
    }

    NormalisationSettings normalisation(const json& nj) const
    {
        NormalisationSettings n;
        try {
            n = normalisationFromJson(nj);
        } catch (const json::exception& e) {
            throw Error(who_ + ": bad normalisation settings (" + e.what() + ")");
        } catch (const Error& e) {
            throw Error(who_ + ": bad normalisation settings (" + e.what() + ")");
        }
        if (nj.contains("neutral_reference")) {
            const std::string name = jsonField<std::string>(nj, "neutral_reference", who_ + " normalisation");
            const std::string what = "the neutral reference";
            n.reference = decodeReference(blobs_.read(name, what), n.canonicalSize, blobs_.where(name, what));
        }
        return n;
    }

private:
    const BlobSource& blobs_;
    std::string who_;
};

} // namespace

nlohmann::json normalisationToJson(const NormalisationSettings& n)
{
    return {{"aligner", n.aligner},
            {"lighting", n.lighting},
            {"marker_transform", n.markerTransform},
            {"transform_smoothing", transformSmoothingName(n.smoothTransform)},
            {"canonical_size", {n.canonicalSize.width, n.canonicalSize.height}}};
}

NormalisationSettings normalisationFromJson(const nlohmann::json& j)
{
    NormalisationSettings n;
    n.aligner = j.at("aligner").get<std::string>();
    n.lighting = j.at("lighting").get<std::string>();
    // Models stored before the setting existed were trained with the similarity transform.
    n.markerTransform = j.value("marker_transform", std::string("similarity"));
    if (n.markerTransform != "similarity" && n.markerTransform != "affine")
        throw Error("marker transform \"" + n.markerTransform + "\" unknown");
    // Models stored before the setting existed were trained with the transform One Euro filtered. A stored value
    // must name one of the two settings: "" (the CLI's "the aligner's default") is as unknown here as a misspelling,
    // and is refused like an unknown marker transform rather than read as one-euro.
    const std::string smoothing = j.value("transform_smoothing", std::string("one-euro"));
    const std::optional<bool> smooth = smoothing.empty() ? std::nullopt : parseTransformSmoothing(smoothing);
    if (!smooth)
        throw Error("transform smoothing \"" + smoothing + "\" unknown");
    n.smoothTransform = *smooth;
    const auto& s = j.at("canonical_size");
    n.canonicalSize = {s.at(0).get<int>(), s.at(1).get<int>()};
    if (n.canonicalSize.width <= 0 || n.canonicalSize.height <= 0 || n.canonicalSize.width > 4096 ||
        n.canonicalSize.height > 4096)
        throw Error("canonical size outside 1..4096");
    if (j.contains("neutral_reference_png")) {
        const std::vector<unsigned char> png = decodeBase64(j.at("neutral_reference_png").get<std::string>());
        n.reference = decodeReference(png, n.canonicalSize, "neutral_reference_png");
    }
    return n;
}

bool hasNeutralReference(const nlohmann::json& normalisation)
{
    return normalisation.is_object() &&
           (normalisation.contains("neutral_reference") || normalisation.contains("neutral_reference_png"));
}

EncodedModel encodeActorModel(const ActorModel& m, const std::string& prefix)
{
    EncodedModel out;
    const auto put = [&](std::string name, std::vector<std::uint8_t> bytes) {
        name = prefix + name;
        out.blobs.push_back({name, std::move(bytes)});
        return name;
    };
    json regions = json::array();
    for (std::size_t r = 0; r < m.regions.size(); ++r) {
        const RegionModel& rm = m.regions[r];
        const std::string rbase = "regions/" + std::to_string(r) + "/";
        const json matrices = {{"neutral_mean", put(rbase + "neutral_mean.camx", encodeVector(rm.neutralMean))},
                               {"B", put(rbase + "B.camx", encodeMatrix(rm.B))},
                               {"M", put(rbase + "M.camx", encodeMatrix(rm.M))},
                               {"gram", put(rbase + "gram.camx", encodeMatrix(rm.gram))}};
        json entries = json::array();
        for (std::size_t e = 0; e < rm.entries.size(); ++e) {
            const SignatureEntry& se = rm.entries[e];
            const std::string ebase = rbase + "entries/" + std::to_string(e) + "/";
            json muscles = json::array();
            for (int mi : se.muscles) {
                if (mi < 0 || static_cast<std::size_t>(mi) >= m.faceTemplate.muscles.size())
                    throw Error("region " + inQuotes(rm.region) + ", entry " + inQuotes(se.name) + ": muscle index " +
                                std::to_string(mi) + " is not in its template");
                muscles.push_back(m.faceTemplate.muscles[static_cast<std::size_t>(mi)].name);
            }
            json ej = {{"name", se.name}, {"muscles", muscles}, {"states", se.phi.cols()}};
            ej["phi"] = put(ebase + "phi.camx", encodeMatrix(se.phi));
            ej["levels"] = put(ebase + "levels.camx", encodeVector(se.levels));
            ej["norms"] = se.norms.size() ? json(put(ebase + "norms.camx", encodeVector(se.norms))) : json();
            entries.push_back(std::move(ej));
        }
        regions.push_back({{"name", rm.region},
                           {"basis", basisKindName(rm.basis)},
                           {"dimension", rm.dimension()},
                           {"components", rm.components()},
                           {"gate",
                            {{"threshold", rm.gate.threshold},
                             {"neutral_mean", rm.gate.neutralMean},
                             {"neutral_std", rm.gate.neutralStd}}},
                           {"matrices", matrices},
                           {"entries", entries}});
    }
    json normalisation = normalisationToJson(m.normalisation);
    if (!m.normalisation.reference.empty()) {
        std::vector<std::uint8_t> png;
        if (!encodeImage(".png", m.normalisation.reference, png))
            throw Error("cannot encode the neutral reference image");
        normalisation["neutral_reference"] = put(kReferenceBlob, std::move(png));
    }
    json opening; // null: not calibrated (the markers aligner, models before it existed)
    if (m.mouthCalibration.calibrated()) {
        const auto named = [&](const std::vector<MouthCalibration::Muscle>& list) {
            json out = json::array();
            for (const MouthCalibration::Muscle& c : list) {
                if (c.muscle < 0 || static_cast<std::size_t>(c.muscle) >= m.faceTemplate.muscles.size())
                    throw Error("the mouth opening's muscle index " + std::to_string(c.muscle) + " is not in its template");
                out.push_back({{"muscle", m.faceTemplate.muscles[static_cast<std::size_t>(c.muscle)].name}, {"full", c.full}});
            }
            return out;
        };
        opening = {{"rest", m.mouthCalibration.rest},
                   {"noise", m.mouthCalibration.noise},
                   {"muscles", named(m.mouthCalibration.muscles)},
                   {"explained", named(m.mouthCalibration.explained)}};
    }
    out.document = {{"basis", basisKindName(m.basis)},
                    {"template", templateToJson(m.faceTemplate)},
                    {"proposed_template", m.proposedTemplate.regions.empty() ? json() : templateToJson(m.proposedTemplate)},
                    {"normalisation", normalisation},
                    {"training", m.trainingParameters.is_null() ? json::object() : m.trainingParameters},
                    {"report", m.report.is_null() ? json::object() : m.report},
                    {"regions", regions}};
    if (!opening.is_null())
        out.document["mouth_opening"] = opening;
    return out;
}

ActorModel decodeActorModel(const nlohmann::json& mj, const BlobSource& blobs, const std::string& actor,
                            const std::string& who)
{
    if (!mj.is_object())
        throw Error(who + ": the model is not a JSON object");
    const Decoder decoder(blobs, who);
    ActorModel m;
    m.actor = actor;
    try {
        m.basis = basisKindFromName(jsonField<std::string>(mj, "basis", who));
    } catch (const Error& e) {
        throw Error(who + ": " + e.what());
    }
    m.faceTemplate = templateFromJson(mj.contains("template") ? mj.at("template") : json(), who + " template");
    if (mj.contains("proposed_template") && !mj.at("proposed_template").is_null())
        m.proposedTemplate = templateFromJson(mj.at("proposed_template"), who + " proposed template");
    m.normalisation = decoder.normalisation(mj.value("normalisation", json()));
    m.mouthCalibration = decoder.mouthCalibration(mj, m.faceTemplate);
    m.trainingParameters = mj.value("training", json::object());
    m.report = mj.value("report", json::object());
    const json& regions = jsonArray(mj, "regions", who, true);
    if (regions.size() != m.faceTemplate.regions.size())
        throw Error(who + ": " + std::to_string(regions.size()) + " region models for " +
                    std::to_string(m.faceTemplate.regions.size()) + " template regions");
    for (std::size_t r = 0; r < regions.size(); ++r)
        m.regions.push_back(decoder.region(regions[r], m.faceTemplate, r));
    return m;
}

} // namespace coart::db
