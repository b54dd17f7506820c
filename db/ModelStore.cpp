#include "db/ModelStore.h"

#include "core/Error.h"
#include "core/io/Base64.h"
#include "core/model/TemplateJson.h"
#include "core/model/TransformSmoothing.h"
#include "db/MatrixBlob.h"
#include "db/Sqlite.h"

#include <opencv2/imgcodecs.hpp>

namespace coart::db {

namespace {

using nlohmann::json;

// A region of the canonical frame has at most 4096x4096 pixels; components and states are far fewer.
constexpr long long kMaxDimension = 4096LL * 4096LL;
constexpr long long kMaxComponents = 4096;

constexpr const char* kInfoQuery =
    "SELECT m.id, m.actor_id, m.name, m.basis, m.created_at, "
    "(SELECT count(*) FROM model_regions r WHERE r.model_id = m.id), "
    "(SELECT coalesce(sum(length(r.neutral_mean) + length(r.basis_b) + length(r.back_m) + length(r.gram)), 0) "
    "FROM model_regions r WHERE r.model_id = m.id) + "
    "(SELECT coalesce(sum(length(e.phi) + length(e.levels) + coalesce(length(e.norms), 0)), 0) FROM model_entries e JOIN model_regions r "
    "ON e.region_id = r.id WHERE r.model_id = m.id), m.normalisation_json FROM models m ";

ModelInfo infoRow(const Statement& s)
{
    ModelInfo i;
    i.id = s.getInt(0);
    i.actor = s.getInt(1);
    i.name = s.getText(2);
    i.basis = basisKindFromName(s.getText(3));
    i.createdAt = s.getText(4);
    i.regions = static_cast<int>(s.getInt(5));
    i.bytes = s.getInt(6);
    try {
        // Listing needs the settings, not the reference image: it stays undecoded until the model is loaded.
        json n = json::parse(s.getText(7));
        i.hasReference = n.erase("neutral_reference_png") > 0;
        i.normalisation = normalisationFromJson(n);
    } catch (const json::exception& e) {
        throw Error("model \"" + i.name + "\": bad normalisation settings (" + e.what() + ")");
    } catch (const Error& e) {
        throw Error("model \"" + i.name + "\": " + e.what());
    }
    return i;
}

json parseJson(const std::string& text, const std::string& what)
{
    try {
        return json::parse(text);
    } catch (const json::exception& e) {
        throw Error(what + ": not valid JSON (" + e.what() + ")");
    }
}

void checkModel(const Connection& c, const std::string& name, const ActorModel& m)
{
    const std::string who = c.name() + ": model \"" + name + "\"";
    if (name.empty())
        throw Error(c.name() + ": a model name must not be empty");
    validateTemplate(m.faceTemplate);
    if (m.regions.size() != m.faceTemplate.regions.size())
        throw Error(who + " has " + std::to_string(m.regions.size()) + " region models for " +
                    std::to_string(m.faceTemplate.regions.size()) + " template regions");
    for (std::size_t r = 0; r < m.regions.size(); ++r) {
        if (m.regions[r].region != m.faceTemplate.regions[r].name)
            throw Error(who + ": region model " + std::to_string(r) + " is \"" + m.regions[r].region +
                        "\" but the template's region is \"" + m.faceTemplate.regions[r].name + "\"");
        validateRegionModel(m.regions[r]);
    }
}

void insertRegions(Connection& c, long long modelId, const ActorModel& m)
{
    Statement reg(c, "INSERT INTO model_regions (model_id, idx, region, basis, dimension, components, gate_threshold, "
                     "gate_mean, gate_std, neutral_mean, basis_b, back_m, gram) VALUES "
                     "(?1, ?2, ?3, ?4, ?5, ?6, ?7, ?8, ?9, ?10, ?11, ?12, ?13)");
    Statement ent(c, "INSERT INTO model_entries (region_id, idx, name, muscles, phi, levels, norms) VALUES "
                     "(?1, ?2, ?3, ?4, ?5, ?6, ?7)");
    for (std::size_t r = 0; r < m.regions.size(); ++r) {
        const RegionModel& rm = m.regions[r];
        reg.reset();
        reg.bind(1, modelId).bind(2, static_cast<long long>(r)).bind(3, rm.region).bind(4, basisKindName(rm.basis));
        reg.bind(5, rm.dimension()).bind(6, rm.components()).bind(7, rm.gate.threshold).bind(8, rm.gate.neutralMean);
        reg.bind(9, rm.gate.neutralStd).bindBlob(10, encodeVector(rm.neutralMean)).bindBlob(11, encodeMatrix(rm.B));
        reg.bindBlob(12, encodeMatrix(rm.M)).bindBlob(13, encodeMatrix(rm.gram)).run();
        const long long regionId = c.lastInsertId();
        for (std::size_t e = 0; e < rm.entries.size(); ++e) {
            const SignatureEntry& se = rm.entries[e];
            ent.reset();
            ent.bind(1, regionId).bind(2, static_cast<long long>(e)).bind(3, se.name).bind(4, json(se.muscles).dump());
            ent.bindBlob(5, encodeMatrix(se.phi)).bindBlob(6, encodeVector(se.levels));
            if (se.norms.size())
                ent.bindBlob(7, encodeVector(se.norms));
            else
                ent.bindNull(7);
            ent.run();
        }
    }
}

} // namespace

nlohmann::json normalisationToJson(const NormalisationSettings& n)
{
    nlohmann::json j = {{"aligner", n.aligner},
                        {"lighting", n.lighting},
                        {"marker_transform", n.markerTransform},
                        {"transform_smoothing", transformSmoothingName(n.smoothTransform)},
                        {"canonical_size", {n.canonicalSize.width, n.canonicalSize.height}}};
    if (!n.reference.empty()) {
        std::vector<unsigned char> png;
        if (!cv::imencode(".png", n.reference, png))
            throw Error("cannot encode the neutral reference image");
        j["neutral_reference_png"] = encodeBase64(png);
    }
    return j;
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
        n.reference = cv::imdecode(png, cv::IMREAD_UNCHANGED);
        if (n.reference.type() != CV_8UC1 || n.reference.size() != n.canonicalSize)
            throw Error("the neutral reference is not an 8-bit grey PNG of the canonical size");
    }
    return n;
}

long long ModelStore::save(long long actor, const std::string& name, const ActorModel& model)
{
    checkModel(c_, name, model);
    Transaction t(c_);
    {
        Statement s(c_, "SELECT 1 FROM actors WHERE id = ?1");
        if (!s.bind(1, actor).step())
            throw Error(c_.name() + ": no actor #" + std::to_string(actor));
    }
    const std::string tpl = writeTemplateJson(model.faceTemplate);
    const std::string norm = normalisationToJson(model.normalisation).dump();
    const std::string params = model.trainingParameters.is_null() ? "{}" : model.trainingParameters.dump();
    const std::string report = model.report.is_null() ? "{}" : model.report.dump();
    const bool proposed = !model.proposedTemplate.regions.empty();
    const std::string proposedTpl = proposed ? writeTemplateJson(model.proposedTemplate) : std::string();
    long long id = 0;
    if (const auto old = find(actor, name)) {
        // Replace in place: the id (and every take referring to it) stays, the regions are rewritten.
        id = old->id;
        Statement(c_, "DELETE FROM model_regions WHERE model_id = ?1").bind(1, id).run();
        Statement up(c_, "UPDATE models SET basis = ?1, template_json = ?2, normalisation_json = ?3, training_json = ?4, "
                         "report_json = ?5, proposed_template_json = ?7, "
                         "created_at = strftime('%Y-%m-%dT%H:%M:%SZ', 'now') WHERE id = ?6");
        up.bind(1, basisKindName(model.basis)).bind(2, tpl).bind(3, norm).bind(4, params).bind(5, report).bind(6, id);
        if (proposed)
            up.bind(7, proposedTpl);
        else
            up.bindNull(7);
        up.run();
    } else {
        Statement ins(c_, "INSERT INTO models (actor_id, name, basis, template_json, normalisation_json, training_json, "
                          "report_json, proposed_template_json, created_at) VALUES (?1, ?2, ?3, ?4, ?5, ?6, ?7, ?8, "
                          "strftime('%Y-%m-%dT%H:%M:%SZ', 'now'))");
        ins.bind(1, actor).bind(2, name).bind(3, basisKindName(model.basis)).bind(4, tpl).bind(5, norm);
        ins.bind(6, params).bind(7, report);
        if (proposed)
            ins.bind(8, proposedTpl);
        else
            ins.bindNull(8);
        ins.run();
        id = c_.lastInsertId();
    }
    insertRegions(c_, id, model);
    t.commit();
    return id;
}

ActorModel ModelStore::load(long long id) const
{
    const ModelInfo info = get(id);
    const std::string who = c_.name() + ": model \"" + info.name + "\"";
    ActorModel m;
    {
        Statement s(c_, "SELECT a.name, m.template_json, m.normalisation_json, m.training_json, m.report_json, "
                        "m.proposed_template_json FROM models m JOIN actors a ON a.id = m.actor_id WHERE m.id = ?1");
        s.bind(1, id);
        if (!s.step())
            throw Error(who + ": its actor is missing");
        m.actor = s.getText(0);
        m.faceTemplate = readTemplateJson(s.getText(1), who + " (template)");
        try {
            m.normalisation = normalisationFromJson(parseJson(s.getText(2), who + " (normalisation)"));
        } catch (const json::exception& e) {
            throw Error(who + ": bad normalisation settings (" + e.what() + ")");
        } catch (const Error& e) {
            throw Error(who + ": bad normalisation settings (" + e.what() + ")");
        }
        m.trainingParameters = parseJson(s.getText(3), who + " (training parameters)");
        m.report = parseJson(s.getText(4), who + " (report)");
        if (!s.isNull(5))
            m.proposedTemplate = readTemplateJson(s.getText(5), who + " (proposed regions)");
    }
    m.basis = info.basis;
    Statement reg(c_, "SELECT id, region, basis, dimension, components, gate_threshold, gate_mean, gate_std, "
                      "neutral_mean, basis_b, back_m, gram FROM model_regions WHERE model_id = ?1 ORDER BY idx");
    Statement ent(c_, "SELECT name, muscles, phi, levels, norms FROM model_entries WHERE region_id = ?1 ORDER BY idx");
    reg.bind(1, id);
    while (reg.step()) {
        RegionModel rm;
        rm.region = reg.getText(1);
        const std::string rwho = who + " region \"" + rm.region + "\"";
        try {
            rm.basis = basisKindFromName(reg.getText(2));
        } catch (const Error& e) {
            throw Error(rwho + ": " + e.what());
        }
        const long long d = reg.getInt(3), k = reg.getInt(4);
        // k = 0: an untrained region (no clip of the session actuated it; RegionModel::trained()).
        if (d <= 0 || d > kMaxDimension || k < 0 || k > kMaxComponents)
            throw Error(rwho + ": implausible size (dimension " + std::to_string(d) + ", components " +
                        std::to_string(k) + ")");
        rm.gate = {reg.getDouble(5), reg.getDouble(6), reg.getDouble(7)};
        rm.neutralMean = decodeVector(reg.getBlob(8), rwho + " neutral mean", d);
        rm.B = decodeMatrix(reg.getBlob(9), rwho + " basis B", {d, k});
        rm.M = decodeMatrix(reg.getBlob(10), rwho + " matrix M", {k, d});
        rm.gram = decodeMatrix(reg.getBlob(11), rwho + " matrix BᵀB", {k, k});
        ent.reset();
        ent.bind(1, reg.getInt(0));
        while (ent.step()) {
            SignatureEntry e;
            e.name = ent.getText(0);
            const std::string ewho = rwho + " entry \"" + e.name + "\"";
            try {
                e.muscles = parseJson(ent.getText(1), ewho).get<std::vector<int>>();
            } catch (const json::exception&) {
                throw Error(ewho + ": muscles must be a list of indices");
            }
            const auto phiBlob = ent.getBlob(2);
            const long long states = matrixBlobShape(phiBlob, ewho + " Φ").cols;
            e.phi = decodeMatrix(phiBlob, ewho + " Φ", {k, states});
            e.levels = decodeVector(ent.getBlob(3), ewho + " levels", states);
            if (!ent.isNull(4))
                e.norms = decodeVector(ent.getBlob(4), ewho + " norms", states);
            rm.entries.push_back(std::move(e));
        }
        try {
            validateRegionModel(rm);
        } catch (const Error& e) {
            throw Error(c_.name() + ": model \"" + info.name + "\": " + e.what());
        }
        m.regions.push_back(std::move(rm));
    }
    if (m.regions.size() != m.faceTemplate.regions.size())
        throw Error(who + ": " + std::to_string(m.regions.size()) + " region models stored for " +
                    std::to_string(m.faceTemplate.regions.size()) + " template regions");
    return m;
}

std::vector<ModelInfo> ModelStore::list(long long actor) const
{
    Statement s(c_, std::string(kInfoQuery) + "WHERE ?1 = 0 OR m.actor_id = ?1 ORDER BY m.actor_id, m.name");
    s.bind(1, actor);
    return collect(s, infoRow);
}

std::optional<ModelInfo> ModelStore::find(long long actor, const std::string& name) const
{
    Statement s(c_, std::string(kInfoQuery) + "WHERE m.actor_id = ?1 AND m.name = ?2");
    s.bind(1, actor).bind(2, name);
    return first(s, infoRow);
}

ModelInfo ModelStore::get(long long id) const
{
    Statement s(c_, std::string(kInfoQuery) + "WHERE m.id = ?1");
    s.bind(1, id);
    if (!s.step())
        throw Error(c_.name() + ": no model #" + std::to_string(id));
    try {
        return infoRow(s);
    } catch (const Error& e) {
        throw Error(c_.name() + ": model #" + std::to_string(id) + ": " + e.what());
    }
}

void ModelStore::remove(long long id)
{
    Transaction t(c_);
    get(id);
    Statement(c_, "DELETE FROM models WHERE id = ?1").bind(1, id).run();
    t.commit();
}

} // namespace coart::db
