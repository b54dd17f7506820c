#include "core/train/Pca.h"

#include "core/Error.h"

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>

namespace coart {

PcaResult pca(const Eigen::MatrixXd& samples, const PcaOptions& options)
{
    const Eigen::Index m = samples.rows();
    const Eigen::Index n = samples.cols();
    if (n < 2)
        throw Error("PCA needs at least 2 samples, got " + std::to_string(n));
    if (m < 1)
        throw Error("PCA: samples have no dimensions");
    if (!samples.allFinite())
        throw Error("PCA: samples contain NaN or Inf");

    PcaResult r;
    r.mean = options.centre ? Eigen::VectorXd(samples.rowwise().mean()) : Eigen::VectorXd::Zero(m);
    const Eigen::MatrixXd centred = samples.colwise() - r.mean;

    // Eigen-decomposition of the smaller of the two scatter matrices; both share their non-zero eigenvalues.
    const bool gram = n < m;
    const Eigen::MatrixXd scatter = gram ? Eigen::MatrixXd(centred.transpose() * centred)
                                         : Eigen::MatrixXd(centred * centred.transpose());
    Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(scatter);
    if (eig.info() != Eigen::Success)
        throw Error("PCA: eigen-decomposition failed");
    // Ascending order from Eigen; walk from the largest.
    const Eigen::VectorXd values = eig.eigenvalues().reverse();
    const Eigen::MatrixXd vectors = eig.eigenvectors().rowwise().reverse();
    const double largest = std::max(values[0], 0.0);
    if (!(largest > 0))
        throw Error("PCA: all samples are identical (rank 0)");
    const double total = values.cwiseMax(0.0).sum();

    int rank = 0;
    while (rank < values.size() && values[rank] > options.rankTolerance * largest)
        ++rank;
    r.rank = rank;

    int k = 0;
    double kept = 0;
    const int cap = options.maxComponents > 0 ? std::min(options.maxComponents, rank) : rank;
    while (k < cap && (k == 0 || kept < options.varianceToKeep * total - 1e-15 * total)) {
        kept += values[k];
        ++k;
    }
    r.explained = kept / total;
    r.variances = values.head(k) / static_cast<double>(n);
    if (gram) {
        // u_i = X v_i / sqrt(λ_i): the left singular vectors from the right ones.
        r.components = centred * vectors.leftCols(k);
        for (int i = 0; i < k; ++i)
            r.components.col(i) /= std::sqrt(values[i]);
    } else {
        r.components = vectors.leftCols(k);
    }
    return r;
}

Whitening whiten(const Eigen::MatrixXd& mixtures, const PcaOptions& options)
{
    // Each column of `mixtures` is one observation of the m mixtures; PCA over those columns.
    Whitening w;
    w.pca = pca(mixtures, options);
    w.mean = w.pca.mean;
    const Eigen::Index k = w.pca.components.cols();
    w.K.resize(k, mixtures.rows());
    for (Eigen::Index i = 0; i < k; ++i)
        w.K.row(i) = w.pca.components.col(i).transpose() / std::sqrt(w.pca.variances[i]);
    return w;
}

} // namespace coart
