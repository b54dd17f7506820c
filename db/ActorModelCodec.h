#pragma once
// ActorModelCodec — the one mapping of a trained actor model (core/model/ActorModel.h) to bytes, used by the
// project file (db/ModelStore.h) and the actor pack (db/ActorPack.h) alike, so a new field is written once.
//
// A model is a JSON document — basis, template, proposed template, normalisation settings, training parameters,
// report, and per region its name, basis, dimension, components, gate and entries (name, muscles by name, state
// count) — plus the blobs the document names: every matrix as a MatrixBlob (db/MatrixBlob.h: shape header and
// CRC-32) and the landmarks' neutral reference face as a PNG. The store keeps the document in `models.document`
// and the blobs in `model_blobs`; the pack keeps the document in manifest.json and the blobs as zip entries
// (docs/project-format.md, docs/actor-pack.md).
//
// Decoding treats the document and the blobs as untrusted: every size is checked for plausibility before a
// matrix is decoded, every matrix against the shape the document gives, and each region with
// validateRegionModel; every error names the model, the region, the entry and the blob.
#include "core/io/NamedBlobs.h"
#include "core/model/ActorModel.h"

#include <nlohmann/json.hpp>

#include <string>
#include <vector>

namespace coart::db {

struct EncodedModel {
    nlohmann::json document;
    std::vector<NamedBlob> blobs; ///< in the order the document names them
};

/// Encodes a model; its blobs are named `prefix` + "regions/R/B.camx", "regions/R/entries/E/phi.camx", … and
/// "neutral_reference.png". Throws coart::Error when an entry's muscle index is not in the model's template.
EncodedModel encodeActorModel(const ActorModel& model, const std::string& prefix = {});

/// Decodes and validates a model of `actor`. `who` begins every error ("<file>: model \"default\"").
ActorModel decodeActorModel(const nlohmann::json& document, const BlobSource& blobs, const std::string& actor,
                            const std::string& who);

/// The normalisation settings as the document holds them (`{"aligner", "lighting", "marker_transform",
/// "transform_smoothing", "canonical_size": [w, h]}`), without the reference image. Reading throws
/// nlohmann::json::exception on a wrong type and coart::Error on an unknown value or a canonical size outside
/// 1..4096; a setting missing from an older model reads as what that model was trained with. A reference inlined
/// as base64 (`neutral_reference_png`: actor packs of version 1, project files before schema version 5) is read.
nlohmann::json normalisationToJson(const NormalisationSettings& n);
NormalisationSettings normalisationFromJson(const nlohmann::json& j);

/// True when a document's normalisation settings carry a neutral reference face (without decoding it).
bool hasNeutralReference(const nlohmann::json& normalisation);

} // namespace coart::db
