#pragma once
// CharacterStore — 2D characters (core/render/Character.h, paper §6) with their art inside the project, written
// and read by the one character codec (core/render/CharacterCodec.h) the character pack uses too:
// `characters.document` holds its JSON document (canvas, feather, per region the placement and discretisation,
// per state sample its provenance: a hand-drawn file, or the clip and frame it was extracted from) and
// `character_blobs` the PNGs it names (the neutral face, each region's mask, one per state sample). Muscles are
// named as in the project's face template. Saving validates the character; loading checks every image's stored
// size against the document before decoding.
#include "core/model/FaceTemplate.h"
#include "core/render/Character.h"

#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace coart::db {

class Connection;

struct CharacterInfo {
    long long id = 0;
    std::string name;
    cv::Size size;
    int regions = 0;
    int samples = 0;
    long long bytes = 0; ///< size of the stored art
    std::string createdAt;
};

class CharacterStore {
public:
    explicit CharacterStore(Connection& c) : c_(c) {}

    /// Saves a character under its name; one of that name is replaced atomically (same id). Returns the id.
    /// `rewrite` (optional, for a character already stored: CharacterEdits) selects the images to encode and
    /// write by their blob name; the others stay as stored.
    long long save(const Character& character, const std::function<bool(const std::string& blob)>& rewrite = {});
    Character load(long long id) const;
    /// The same with the project's face template (projectTemplate()) already read: an edit (CharacterEdits)
    /// loads and saves with one parse of it.
    long long save(const Character& character, const FaceTemplate& projectTemplate,
                   const std::function<bool(const std::string& blob)>& rewrite);
    Character load(long long id, const FaceTemplate& projectTemplate) const;
    /// The template that names the muscles in the stored documents (the project's, templates row 1).
    FaceTemplate projectTemplate() const;
    std::vector<CharacterInfo> list() const;
    std::optional<CharacterInfo> find(const std::string& name) const;
    CharacterInfo get(long long id) const;
    void remove(long long id);

private:
    Connection& c_;
};

} // namespace coart::db
