#pragma once
// FastICA — Hyvärinen's fixed-point algorithm ("Fast and Robust Fixed-Point Algorithms for Independent Component
// Analysis", IEEE TNN 10(3), 1999), on Eigen. The paper (§5.1, eq. 1) uses it to estimate the independent
// signature basis B of a region's training samples S = A B.
#include "core/train/Pca.h"

#include <Eigen/Core>

#include <cstdint>
#include <string>

namespace coart {

/// The non-quadratic contrast G, through its derivative g (Hyvärinen 1999, eqs 40–42).
enum class IcaContrast {
    LogCosh, ///< g(u) = tanh(a u): a good general-purpose choice
    Exp,     ///< g(u) = u exp(−u²/2): robust, for super-Gaussian sources
    Cube,    ///< g(u) = u³: kurtosis, for sub-Gaussian sources
};
enum class IcaOrthogonalization {
    Symmetric, ///< all components at once, W ← (W Wᵀ)^−½ W
    Deflation, ///< one at a time, Gram–Schmidt against those found
};

const char* icaContrastName(IcaContrast c);
IcaContrast icaContrastFromName(const std::string& name); ///< logcosh | exp | cube, else coart::Error

struct FastIcaOptions {
    IcaContrast contrast = IcaContrast::LogCosh;
    IcaOrthogonalization orthogonalization = IcaOrthogonalization::Symmetric;
    int components = 0;          ///< k (0: all components the whitening keeps)
    double varianceToKeep = 1.0; ///< whitening's dimension reduction when components == 0
    double tolerance = 1e-4;     ///< convergence: max |1 − |⟨w_new, w_old⟩|| below this (scikit-learn's default)
    int maxIterations = 1000;
    double logcoshAlpha = 1.0;   ///< a in tanh(a u), in [1, 2]
    std::uint64_t seed = 1;      ///< the random start; the same seed gives the same result
};

struct FastIcaResult {
    Eigen::VectorXd mean;      ///< m, removed from the mixtures before whitening
    Eigen::MatrixXd whitening; ///< k x m, K
    Eigen::MatrixXd rotation;  ///< k x k, orthogonal W acting on whitened data
    Eigen::MatrixXd unmixing;  ///< k x m, W K: sources = unmixing (mixtures − mean)
    Eigen::MatrixXd mixing;    ///< m x k, pseudo-inverse of unmixing
    Eigen::MatrixXd sources;   ///< k x N, unit variance, signed so that each has positive skew
    int iterations = 0;        ///< the most any component needed
    double explained = 0;      ///< fraction of variance the whitening kept
};

/// `mixtures`: m x N (m observed mixtures, N samples each). Throws coart::Error on non-finite input, too few
/// samples, more components than the data's rank, or when the iteration does not converge within
/// maxIterations (naming the contrast, tolerance and what was reached) — it never returns an unconverged or
/// non-finite basis.
FastIcaResult fastIca(const Eigen::MatrixXd& mixtures, const FastIcaOptions& options = {});

/// Amari's performance index of P = W A (0 for a perfect separation up to permutation and scale), normalised
/// to [0, 1] by 1 / (2 k (k − 1)).
double amariIndex(const Eigen::MatrixXd& P);

} // namespace coart
