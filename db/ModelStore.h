#pragma once
// ModelStore — trained actor models (core/model/ActorModel.h) in the project, written and read by the one model
// codec (db/ActorModelCodec.h) the actor pack uses too: `models.document` holds its JSON document (template,
// normalisation settings, training parameters, report, regions, entries) and `model_blobs` the blobs it names
// (every matrix of paper §5.1, eq. 5, as a MatrixBlob with a shape header and checksum, and the neutral reference
// face as a PNG). Loading checks every stored shape against the document's dimension and component count before
// decoding, then validateRegionModel.
#include "core/model/ActorModel.h"
#include "db/ActorModelCodec.h"

#include <optional>
#include <string>
#include <vector>

namespace coart::db {

class Connection;

struct ModelInfo {
    long long id = 0;
    long long actor = 0;
    std::string name;
    BasisKind basis = BasisKind::Ica;
    int regions = 0;
    long long bytes = 0; ///< size of the stored matrices
    std::string createdAt;
    /// How its frames were aligned and normalised (analysis repeats it), without the neutral reference image
    /// (decoded only by load()); hasReference says whether the model has one.
    NormalisationSettings normalisation;
    bool hasReference = false;
};

class ModelStore {
public:
    explicit ModelStore(Connection& c) : c_(c) {}

    /// Saves `model` as the actor's model `name`. An existing model of that name is replaced atomically (same
    /// id, so takes keep referring to it). The model is validated first. Returns the model id.
    long long save(long long actor, const std::string& name, const ActorModel& model);
    /// Loads and validates a model; its `actor` is the actor's name. Throws coart::Error naming the model and the
    /// region or matrix when the stored data is damaged.
    ActorModel load(long long id) const;

    std::vector<ModelInfo> list(long long actor = 0) const; ///< 0: every actor's
    std::optional<ModelInfo> find(long long actor, const std::string& name) const;
    /// The model a step uses when none is named: the actor's "default" (what `coart train` writes and every
    /// `--model` option defaults to), else its newest; nothing for an untrained actor. The CLI and the studio
    /// both pick through here.
    std::optional<ModelInfo> preferred(long long actor) const;
    ModelInfo get(long long id) const;
    void remove(long long id);

private:
    Connection& c_;
};

} // namespace coart::db
