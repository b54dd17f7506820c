#pragma once
// Training one co-articulation region (paper §5.1): S_j = ∪ X_i centred on the neutral mean, the signature basis
// B_j by FastICA (eq. 1) or PCA, the back-substitution matrix M_j = V D⁺ Uᵀ (eq. 5) and the muscle signature sets
// Φ_i = ψ(X_i, B_j) with ψ(x) = ĉ/‖ĉ‖, ĉ = M_j x (eq. 2).
#include "core/model/RegionModel.h"
#include "core/train/FastIca.h"

#include <Eigen/Core>

#include <string>
#include <vector>

namespace coart {

/// The samples of one region from a training session.
struct RegionTrainingSet {
    std::string region;
    Eigen::MatrixXd neutral; ///< d x n0, samples of the neutral clip
    struct Entry {
        std::string name;         ///< muscle or pseudo-muscle name
        std::vector<int> muscles; ///< one index, or several for a pseudo-muscle (§5.1.1)
        Eigen::MatrixXd samples;  ///< d x n, X_i: the bounded gesture, first non-neutral frame → first peak frame
        Eigen::VectorXd levels;   ///< optional n actuation levels; empty: (t + 1) / n, the paper's normalisation
    };
    std::vector<Entry> entries;
    /// d x n_r, optional: the region at rest while the actor performs the other regions' gestures (their pose,
    /// lighting and neighbouring motion). Nuisance for the neutral gate and the noise whitening, never a state.
    Eigen::MatrixXd rest;
};

struct BasisOptions {
    BasisKind kind = BasisKind::Ica;
    double varianceToKeep = 0.95; ///< k: smallest number of components explaining this much of S's energy …
    int maxComponents = 16;       ///< … capped here
    double rankTolerance = 1e-6;  ///< singular values below tolerance * largest are dropped from D⁺ (eq. 5)
    /// Neutral gate: threshold = rest mean statistic + gateSigmas * std. 5, not 3: a performance moves the head
    /// and the light more than a training session does, so its rest frames may spread wider than the session's
    /// (on the synthetic hard set 3σ gains half a point of active-muscle accuracy and loses a third of a point of
    /// neutral accuracy; README "Accuracy").
    double gateSigmas = 5.0;
    bool whitenNoise = true;      ///< whiten ĉ by the rest samples' covariance (beyond the paper, see trainRegion)
    double whiteningShrinkage = 0.3; ///< λ of Σ' = (1 − λ) Σ + λ tr(Σ)/k I, so no direction is amplified unboundedly
    FastIcaOptions ica;           ///< contrast, orthogonalisation, tolerance, seed (components is set from k)
};

struct RegionTrainingReport {
    std::string region;
    BasisKind basis = BasisKind::Ica;
    int samples = 0;          ///< columns of S_j
    int dimension = 0;        ///< pixels per sample
    int components = 0;       ///< k
    int rank = 0;             ///< numerical rank of S_j (about the neutral mean)
    double explained = 0;     ///< energy fraction the k components keep
    int icaIterations = 0;    ///< 0 for PCA
    int icaAttempts = 0;      ///< starts FastICA needed (another seed when one cycles without converging)
    double gateThreshold = 0;
};

/// M = V D⁺ Uᵀ from the thin SVD B = U D Vᵀ (eq. 5); singular values below rankTolerance * σ_max are treated as 0.
/// `rank` receives the number kept. Throws coart::Error for an empty or non-finite B.
Eigen::MatrixXd backSubstitution(const Eigen::MatrixXd& B, double rankTolerance = 1e-8, int* rank = nullptr);

/// ψ applied to each column of `centred` (samples minus the neutral mean): the unit signatures ĉ/‖ĉ‖.
/// Throws coart::Error naming `who` when a sample has no component in the basis (‖ĉ‖ = 0).
Eigen::MatrixXd signatures(const Eigen::MatrixXd& M, const Eigen::MatrixXd& centred, const std::string& who);

/// Trains the region. Throws coart::Error naming the region on: no neutral samples, no entries, an entry with no
/// samples, mismatched sample lengths, NaN/Inf, fewer than 2 samples in S_j, S_j identical to neutral (rank 0),
/// a sample without motion, levels of the wrong length or outside (0,1], or FastICA not converging.
RegionModel trainRegion(const RegionTrainingSet& set, const BasisOptions& options = {},
                        RegionTrainingReport* report = nullptr);

} // namespace coart
