#include "db/CharacterStore.h"

#include "core/Error.h"
#include "core/model/TemplateJson.h"
#include "core/render/CharacterCodec.h"
#include "db/BlobTable.h"
#include "db/Sqlite.h"

#include <nlohmann/json.hpp>

#include <set>

namespace coart::db {

namespace {

using nlohmann::json;

// The listing reads what it shows out of the document and the blobs' sizes without decoding an image.
constexpr const char* kInfoQuery =
    "SELECT c.id, c.name, json_extract(c.document, '$.canvas[0]'), json_extract(c.document, '$.canvas[1]'), "
    "c.created_at, json_array_length(c.document, '$.regions'), "
    "(SELECT count(*) FROM character_blobs b WHERE b.character_id = c.id AND b.name LIKE 'states/%'), "
    "(SELECT coalesce(sum(length(b.data)), 0) FROM character_blobs b WHERE b.character_id = c.id) FROM characters c ";

CharacterInfo infoRow(const Statement& s)
{
    CharacterInfo i;
    i.id = s.getInt(0);
    i.name = s.getText(1);
    i.size = {static_cast<int>(s.getInt(2)), static_cast<int>(s.getInt(3))};
    i.createdAt = s.getText(4);
    i.regions = static_cast<int>(s.getInt(5));
    i.samples = static_cast<int>(s.getInt(6));
    i.bytes = s.getInt(7);
    return i;
}

// Every blob name a document refers to.
std::set<std::string> blobNames(const json& doc)
{
    std::set<std::string> names{doc.at("neutral").get<std::string>()};
    for (const json& r : doc.at("regions")) {
        names.insert(r.at("mask").get<std::string>());
        for (const json& m : r.at("muscles"))
            for (const json& s : m.at("samples"))
                names.insert(s.at("image").get<std::string>());
    }
    if (doc.contains("mouth")) {
        const json& mouth = doc.at("mouth");
        names.insert(mouth.at("mask").get<std::string>());
        for (const json& s : mouth.at("shapes"))
            names.insert(s.at("image").get<std::string>());
    }
    return names;
}

} // namespace

FaceTemplate CharacterStore::projectTemplate() const
{
    Statement s(c_, "SELECT json FROM templates WHERE id = 1");
    if (!s.step())
        throw Error(c_.name() + ": the project has no face template");
    return readTemplateJson(s.getText(0), c_.name() + " (face template)");
}

long long CharacterStore::save(const Character& ch, const std::function<bool(const std::string& blob)>& rewrite)
{
    return save(ch, projectTemplate(), rewrite);
}

long long CharacterStore::save(const Character& ch, const FaceTemplate& t,
                               const std::function<bool(const std::string& blob)>& rewrite)
{
    Transaction tx(c_);
    // Only the id: the listing's query (find) sums the blobs' sizes, which a save does not need.
    std::optional<long long> old;
    {
        Statement s(c_, "SELECT id FROM characters WHERE name = ?1");
        if (s.bind(1, ch.name).step())
            old = s.getInt(0);
    }
    EncodedCharacter encoded;
    try {
        encoded = encodeCharacter(ch, t, old ? rewrite : std::function<bool(const std::string&)>());
    } catch (const Error& e) {
        throw Error(c_.name() + ": " + e.what());
    }
    long long id = 0;
    BlobTable blobs(c_, "character_blobs", "character_id");
    if (old) {
        id = *old;
        Statement(c_, "UPDATE characters SET document = ?1 WHERE id = ?2").bind(1, encoded.document.dump()).bind(2, id).run();
        // Images no longer named (fewer states) go; the ones encoded replace theirs.
        blobs.keepOnly(id, blobNames(encoded.document));
    } else {
        Statement ins(c_, "INSERT INTO characters (name, document, created_at) VALUES "
                          "(?1, ?2, strftime('%Y-%m-%dT%H:%M:%SZ', 'now'))");
        ins.bind(1, ch.name).bind(2, encoded.document.dump()).run();
        id = c_.lastInsertId();
    }
    blobs.write(id, encoded.blobs);
    tx.commit();
    return id;
}

Character CharacterStore::load(long long id) const { return load(id, projectTemplate()); }

Character CharacterStore::load(long long id, const FaceTemplate& t) const
{
    Statement s(c_, "SELECT name, document FROM characters WHERE id = ?1");
    if (!s.bind(1, id).step())
        throw Error(c_.name() + ": no character #" + std::to_string(id));
    const std::string who = c_.name() + ": character \"" + s.getText(0) + "\"";
    json document;
    try {
        document = json::parse(s.getText(1));
    } catch (const json::exception& e) {
        throw Error(who + ": not valid JSON (" + e.what() + ")");
    }
    BlobTable table(c_, "character_blobs", "character_id");
    const BlobSource blobs = table.source(id, who);
    Character ch = decodeCharacter(document, blobs, t, c_.name(), true);
    // The name column is the character's name (what lists, find() and a rename change); the document's copy
    // stays as it was written, so a renamed character loaded back said its old name.
    ch.name = s.getText(0);
    // A sample outlives the clip it was extracted from: the reference is provenance only.
    Statement clip(c_, "SELECT 1 FROM clips WHERE id = ?1");
    const auto forgetGoneClip = [&](SampleProvenance& p) {
        if (p.clip <= 0)
            return;
        clip.reset();
        if (!clip.bind(1, p.clip).step())
            p.clip = 0;
    };
    for (CharacterRegion& r : ch.regions)
        for (StateSample& sample : r.samples)
            forgetGoneClip(sample.provenance);
    for (MouthDrawing& d : ch.mouth.drawings)
        forgetGoneClip(d.provenance);
    return ch;
}

std::vector<CharacterInfo> CharacterStore::list() const
{
    Statement s(c_, std::string(kInfoQuery) + "ORDER BY c.name");
    return collect(s, infoRow);
}

std::optional<CharacterInfo> CharacterStore::find(const std::string& name) const
{
    Statement s(c_, std::string(kInfoQuery) + "WHERE c.name = ?1");
    s.bind(1, name);
    return first(s, infoRow);
}

CharacterInfo CharacterStore::get(long long id) const
{
    Statement s(c_, std::string(kInfoQuery) + "WHERE c.id = ?1");
    s.bind(1, id);
    if (!s.step())
        throw Error(c_.name() + ": no character #" + std::to_string(id));
    return infoRow(s);
}

void CharacterStore::remove(long long id)
{
    Transaction t(c_);
    get(id);
    Statement(c_, "DELETE FROM characters WHERE id = ?1").bind(1, id).run();
    t.commit();
}

} // namespace coart::db
