#include "core/train/FastIca.h"

#include "core/Error.h"
#include "core/io/EnumNames.h"

#include <Eigen/Eigenvalues>
#include <Eigen/SVD>

#include <cmath>
#include <random>

namespace coart {

namespace {

// g and g' applied elementwise to u = W z (Hyvärinen 1999, eqs 40–42).
void contrast(IcaContrast c, double a, const Eigen::MatrixXd& u, Eigen::MatrixXd& g, Eigen::MatrixXd& dg)
{
    switch (c) {
    case IcaContrast::LogCosh:
        g = (a * u.array()).tanh().matrix();
        dg = (a * (1.0 - g.array().square())).matrix();
        break;
    case IcaContrast::Exp: {
        const Eigen::ArrayXXd e = (-0.5 * u.array().square()).exp();
        g = (u.array() * e).matrix();
        dg = ((1.0 - u.array().square()) * e).matrix();
        break;
    }
    case IcaContrast::Cube:
        g = u.array().cube().matrix();
        dg = (3.0 * u.array().square()).matrix();
        break;
    }
}

// (W Wᵀ)^−½ W: the symmetric decorrelation of eq. 44.
Eigen::MatrixXd symmetricDecorrelation(const Eigen::MatrixXd& W)
{
    Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(W * W.transpose());
    const Eigen::VectorXd inv = eig.eigenvalues().cwiseMax(1e-300).cwiseSqrt().cwiseInverse();
    return eig.eigenvectors() * inv.asDiagonal() * eig.eigenvectors().transpose() * W;
}

Eigen::MatrixXd randomMatrix(Eigen::Index rows, Eigen::Index cols, std::uint64_t seed)
{
    // mt19937_64 and a hand-made Box–Muller so the start is identical on every standard library.
    std::mt19937_64 rng(seed);
    auto uniform = [&] { return (static_cast<double>(rng() >> 11) + 0.5) * (1.0 / 9007199254740992.0); };
    Eigen::MatrixXd R(rows, cols);
    for (Eigen::Index i = 0; i < R.size(); ++i)
        R.data()[i] = std::sqrt(-2.0 * std::log(uniform())) * std::cos(2.0 * 3.14159265358979323846 * uniform());
    return R;
}

std::string failure(const FastIcaOptions& o, int iterations, double reached)
{
    return std::string("FastICA (") + icaContrastName(o.contrast) + ", " +
           (o.orthogonalization == IcaOrthogonalization::Symmetric ? "symmetric" : "deflation") +
           ") did not converge in " + std::to_string(iterations) + " iterations: change " + std::to_string(reached) +
           " > tolerance " + std::to_string(o.tolerance);
}

} // namespace

namespace {
constexpr EnumNames<IcaContrast, 3> kContrasts{
    {{IcaContrast::LogCosh, "logcosh"}, {IcaContrast::Exp, "exp"}, {IcaContrast::Cube, "cube"}}};
} // namespace

const char* icaContrastName(IcaContrast c) { return enumName(kContrasts, c); }

IcaContrast icaContrastFromName(const std::string& name) { return enumFromName(kContrasts, name, "ICA contrast"); }

FastIcaResult fastIca(const Eigen::MatrixXd& mixtures, const FastIcaOptions& o)
{
    if (mixtures.rows() < 1 || mixtures.cols() < 2)
        throw Error("FastICA needs at least one signal of at least 2 samples");
    if (o.tolerance <= 0 || o.maxIterations < 1)
        throw Error("FastICA: tolerance must be > 0 and the iteration cap >= 1");

    PcaOptions po;
    po.varianceToKeep = o.components > 0 ? 1.0 : o.varianceToKeep;
    const Whitening wh = whiten(mixtures, po);
    if (o.components > wh.pca.rank)
        throw Error("FastICA: " + std::to_string(o.components) + " components asked for, but the data have rank " +
                    std::to_string(wh.pca.rank));
    const Eigen::Index k = o.components > 0 ? o.components : wh.K.rows();
    if (mixtures.cols() <= k)
        throw Error("FastICA needs more samples (" + std::to_string(mixtures.cols()) + ") than components (" +
                    std::to_string(k) + ")");
    const Eigen::MatrixXd K = wh.K.topRows(k);
    const Eigen::MatrixXd Z = K * (mixtures.colwise() - wh.mean); // k x N, identity covariance
    const double N = static_cast<double>(Z.cols());

    FastIcaResult r;
    r.mean = wh.mean;
    r.whitening = K;
    r.explained = wh.pca.variances.head(k).sum() / wh.pca.variances.sum() * wh.pca.explained;

    Eigen::MatrixXd W = randomMatrix(k, k, o.seed);
    Eigen::MatrixXd g, dg;
    if (o.orthogonalization == IcaOrthogonalization::Symmetric) {
        W = symmetricDecorrelation(W);
        // Eq. 43 for all rows, then decorrelation. When the iteration cycles between nearly Gaussian directions
        // (it stops improving), the update is damped — W ← W + mu (W⁺ − W) with mu halved — in the spirit of
        // Hyvärinen's stabilised FastICA; mu = 1 is the plain fixed point.
        double change = 1, best = 1e300, mu = 1.0;
        int it = 0, stalled = 0;
        for (; it < o.maxIterations; ++it) {
            contrast(o.contrast, o.logcoshAlpha, W * Z, g, dg);
            Eigen::MatrixXd Wfp =
                symmetricDecorrelation((g * Z.transpose()) / N - (dg.rowwise().mean()).asDiagonal() * W);
            if (mu < 1.0) {
                for (Eigen::Index i = 0; i < k; ++i)
                    if (Wfp.row(i).dot(W.row(i)) < 0)
                        Wfp.row(i) *= -1; // the fixed point's sign is arbitrary; damp towards the same direction
                Wfp = symmetricDecorrelation(W + mu * (Wfp - W));
            }
            const Eigen::MatrixXd& Wnew = Wfp;
            change = ((Wnew * W.transpose()).diagonal().cwiseAbs().array() - 1.0).abs().maxCoeff();
            W = Wnew;
            if (!W.allFinite())
                throw Error("FastICA: the iteration produced non-finite values");
            if (change < o.tolerance)
                break;
            if (change < best) {
                best = change;
                stalled = 0;
            } else if (++stalled >= 20 && mu > 0.05) {
                mu *= 0.5;
                stalled = 0;
                best = change;
            }
        }
        if (change >= o.tolerance)
            throw Error(failure(o, it, change));
        r.iterations = it + 1;
    } else {
        for (Eigen::Index p = 0; p < k; ++p) {
            Eigen::VectorXd w = W.row(p).transpose();
            auto deflate = [&](Eigen::VectorXd& v) {
                // Gram–Schmidt against the components already found (eq. 45), then unit length.
                for (Eigen::Index j = 0; j < p; ++j)
                    v -= v.dot(W.row(j).transpose()) * W.row(j).transpose();
                v.normalize();
            };
            deflate(w);
            double change = 1;
            int it = 0;
            for (; it < o.maxIterations; ++it) {
                contrast(o.contrast, o.logcoshAlpha, w.transpose() * Z, g, dg);
                Eigen::VectorXd wNew = (Z * g.transpose()) / N - dg.mean() * w;
                deflate(wNew);
                change = std::abs(std::abs(wNew.dot(w)) - 1.0);
                w = wNew;
                if (!w.allFinite())
                    throw Error("FastICA: the iteration produced non-finite values");
                if (change < o.tolerance)
                    break;
            }
            if (change >= o.tolerance)
                throw Error(failure(o, it, change) + " (component " + std::to_string(p) + ")");
            r.iterations = std::max(r.iterations, it + 1);
            W.row(p) = w.transpose();
        }
    }

    // Fix each component's sign (ICA leaves it free) by its skew, so results are reproducible and comparable.
    Eigen::MatrixXd S = W * Z;
    for (Eigen::Index i = 0; i < k; ++i) {
        const double skew = S.row(i).array().cube().mean();
        if (skew < 0) {
            W.row(i) *= -1;
            S.row(i) *= -1;
        }
    }
    r.rotation = W;
    r.unmixing = W * K;
    r.sources = S;
    r.mixing = r.unmixing.completeOrthogonalDecomposition().pseudoInverse();
    if (!r.unmixing.allFinite() || !r.sources.allFinite() || !r.mixing.allFinite())
        throw Error("FastICA: non-finite result");
    return r;
}

double amariIndex(const Eigen::MatrixXd& P)
{
    const Eigen::MatrixXd A = P.cwiseAbs();
    const Eigen::Index k = A.rows();
    if (k < 2 || A.cols() != k)
        throw Error("Amari index needs a square matrix of size >= 2");
    double sum = 0;
    for (Eigen::Index i = 0; i < k; ++i)
        sum += A.row(i).sum() / A.row(i).maxCoeff() - 1.0;
    for (Eigen::Index j = 0; j < k; ++j)
        sum += A.col(j).sum() / A.col(j).maxCoeff() - 1.0;
    return sum / (2.0 * k * (k - 1));
}

} // namespace coart
