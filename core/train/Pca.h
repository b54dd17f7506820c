#pragma once
// Principal components of a set of column samples: the whitening step of FastICA and the PCA signature basis
// (the comparison the paper's §8 asks for).
#include <Eigen/Core>

namespace coart {

struct PcaOptions {
    bool centre = true;            ///< subtract the column mean first (false: components about the origin)
    double varianceToKeep = 1.0;   ///< smallest k whose components explain at least this fraction of the energy
    int maxComponents = 0;         ///< cap on k (0: no cap)
    double rankTolerance = 1e-10;  ///< eigenvalues below tolerance * largest count as zero (numerical rank)
};

struct PcaResult {
    Eigen::VectorXd mean;        ///< m (zero when not centred)
    Eigen::MatrixXd components;  ///< m x k, orthonormal columns, by decreasing variance
    Eigen::VectorXd variances;   ///< k variances (energy / N) along the components
    double explained = 0;        ///< fraction of the total energy the k components explain
    int rank = 0;                ///< numerical rank of the (centred) samples
};

/// `samples`: m x N, one sample per column, N >= 2, all finite. Uses the N x N Gram matrix when N < m (images:
/// few samples of many pixels) and the m x m covariance otherwise. Throws coart::Error on non-finite input, fewer
/// than 2 samples, or rank 0 (all samples equal).
PcaResult pca(const Eigen::MatrixXd& samples, const PcaOptions& options = {});

/// Whitening of mixtures: `mixtures` is m x N (m mixtures of N samples each, as FastICA sees them). Returns the
/// k x m matrix K with K (mixtures − mean) having identity covariance over the N samples, the mean, and the PCA.
struct Whitening {
    Eigen::VectorXd mean;  ///< m
    Eigen::MatrixXd K;     ///< k x m
    PcaResult pca;
};
Whitening whiten(const Eigen::MatrixXd& mixtures, const PcaOptions& options = {});

} // namespace coart
