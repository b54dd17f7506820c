#pragma once
// CharacterCodec — the one mapping of a character (core/render/Character.h) to bytes, used by the project file
// (db/CharacterStore.h, db/CharacterEdits.h) and the character pack (core/render/CharacterPack.h) alike, so a new
// field is written once.
//
// A character is a JSON document — name, canvas, feather, the neutral face's image, and per region its name,
// placement, mask image and per muscle (by its name in the face template) the number of states and per state the
// sample's image and provenance, and the mouth shapes when it has them (area, mask, per drawn shape its image and
// provenance) — plus the PNG blobs the document names: `neutral.png`, `masks/REGION.png`,
// `states/REGION/MUSCLE-K.png`, `mouth/mask.png`, `mouth/A.png` … `mouth/X.png` (docs/character-pack.md,
// docs/project-format.md).
//
// Decoding treats the document and the blobs as untrusted: every size is checked before an image is decoded
// (the PNG header against the placement), muscles against the template, and the result with validateCharacter;
// every error names the character, the region, the muscle, the state and the blob.
#include "core/io/NamedBlobs.h"
#include "core/model/FaceTemplate.h"
#include "core/render/Character.h"

#include <nlohmann/json.hpp>

#include <functional>
#include <string>
#include <vector>

namespace coart {

struct EncodedCharacter {
    nlohmann::json document;
    std::vector<NamedBlob> blobs; ///< the images asked for, in the order the document names them
};

/// Encodes a validated character; muscle names come from `faceTemplate`. `encode(name)` (optional) chooses the
/// images to encode (an edit rewrites only what changed); the document names every image either way. Throws
/// coart::Error when the character is invalid or a muscle is not in the template.
EncodedCharacter encodeCharacter(const Character& character, const FaceTemplate& faceTemplate,
                                 const std::function<bool(const std::string& name)>& encode = {});

/// The blob names of region `region`'s mask and of its samples begin with these (for a partial encode).
std::string characterMaskBlob(const std::string& region);
std::string characterStatesPrefix(const std::string& region);
/// The blobs of a mouth shape's drawing and of the mouth area's mask.
std::string characterMouthBlob(MouthShape shape);
std::string characterMouthMaskBlob();
/// The blob of muscle `muscle`'s state `state` in region `region`.
std::string characterSampleBlob(const std::string& region, const std::string& muscle, int state);

/// Decodes and validates a character against `faceTemplate` (region and muscle names). `who` begins every error.
/// `keepClips`: a clip provenance keeps its clip id (a project's own characters) or reads it as 0 (a pack from
/// another project, where the id means nothing).
Character decodeCharacter(const nlohmann::json& document, const BlobSource& blobs, const FaceTemplate& faceTemplate,
                          const std::string& who, bool keepClips);

} // namespace coart
