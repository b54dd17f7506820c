#include "db/ModelStore.h"

#include "core/Error.h"
#include "core/model/TemplateJson.h"
#include "db/BlobTable.h"
#include "db/Sqlite.h"

namespace coart::db {

namespace {

using nlohmann::json;

// The listing reads what it shows out of the document without decoding a matrix or the reference image.
constexpr const char* kInfoQuery =
    "SELECT m.id, m.actor_id, m.name, json_extract(m.document, '$.basis'), m.created_at, "
    "json_array_length(m.document, '$.regions'), "
    "(SELECT coalesce(sum(length(b.data)), 0) FROM model_blobs b WHERE b.model_id = m.id AND b.name LIKE '%.camx'), "
    "json_extract(m.document, '$.normalisation') FROM models m ";

ModelInfo infoRow(const Statement& s)
{
    ModelInfo i;
    i.id = s.getInt(0);
    i.actor = s.getInt(1);
    i.name = s.getText(2);
    i.createdAt = s.getText(4);
    i.regions = static_cast<int>(s.getInt(5));
    i.bytes = s.getInt(6);
    try {
        i.basis = basisKindFromName(s.getText(3));
        const json n = json::parse(s.getText(7));
        i.hasReference = hasNeutralReference(n);
        i.normalisation = normalisationFromJson(n);
    } catch (const json::exception& e) {
        throw Error("model \"" + i.name + "\": bad normalisation settings (" + e.what() + ")");
    } catch (const Error& e) {
        throw Error("model \"" + i.name + "\": " + e.what());
    }
    return i;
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

} // namespace

long long ModelStore::save(long long actor, const std::string& name, const ActorModel& model)
{
    checkModel(c_, name, model);
    EncodedModel encoded;
    try {
        encoded = encodeActorModel(model);
    } catch (const Error& e) {
        throw Error(c_.name() + ": model \"" + name + "\": " + e.what());
    }
    const std::string document = encoded.document.dump();
    Transaction t(c_);
    {
        Statement s(c_, "SELECT 1 FROM actors WHERE id = ?1");
        if (!s.bind(1, actor).step())
            throw Error(c_.name() + ": no actor #" + std::to_string(actor));
    }
    long long id = 0;
    if (const auto old = find(actor, name)) {
        // Replace in place: the id (and every take referring to it) stays, the blobs are rewritten.
        id = old->id;
        Statement(c_, "DELETE FROM model_blobs WHERE model_id = ?1").bind(1, id).run();
        Statement(c_, "UPDATE models SET document = ?1, created_at = strftime('%Y-%m-%dT%H:%M:%SZ', 'now') WHERE id = ?2")
            .bind(1, document)
            .bind(2, id)
            .run();
    } else {
        Statement ins(c_, "INSERT INTO models (actor_id, name, document, created_at) VALUES (?1, ?2, ?3, "
                          "strftime('%Y-%m-%dT%H:%M:%SZ', 'now'))");
        ins.bind(1, actor).bind(2, name).bind(3, document).run();
        id = c_.lastInsertId();
    }
    BlobTable(c_, "model_blobs", "model_id").write(id, encoded.blobs);
    t.commit();
    return id;
}

ActorModel ModelStore::load(long long id) const
{
    const std::string who = c_.name() + ": model \"" + get(id).name + "\"";
    Statement s(c_, "SELECT a.name, m.document FROM models m JOIN actors a ON a.id = m.actor_id WHERE m.id = ?1");
    s.bind(1, id);
    if (!s.step())
        throw Error(who + ": its actor is missing");
    json document;
    try {
        document = json::parse(s.getText(1));
    } catch (const json::exception& e) {
        throw Error(who + ": not valid JSON (" + e.what() + ")");
    }
    BlobTable table(c_, "model_blobs", "model_id");
    const BlobSource blobs = table.source(id, who);
    ActorModel m = decodeActorModel(document, blobs, s.getText(0), who);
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

std::optional<ModelInfo> ModelStore::preferred(long long actor) const
{
    if (auto model = find(actor, "default"))
        return model;
    Statement s(c_, std::string(kInfoQuery) + "WHERE m.actor_id = ?1 ORDER BY m.id DESC LIMIT 1");
    s.bind(1, actor);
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
