// core/train: PCA whitening, FastICA, the back-substitution matrix of eq. 5 and region training's errors.
#include "core/Error.h"
#include "core/synth/ToyRegion.h"
#include "core/toy/ToyEvaluation.h"
#include "core/train/FastIca.h"
#include "core/train/GatedEntries.h"
#include "core/train/Pca.h"
#include "core/train/SignatureBasis.h"

#include <Eigen/Dense>

#include <QtTest>

#include <cmath>
#include <random>

using namespace coart;

Q_DECLARE_METATYPE(coart::IcaContrast)
Q_DECLARE_METATYPE(coart::IcaOrthogonalization)

namespace {

// Four independent non-Gaussian sources (2 sub-, 2 super-Gaussian) of N samples, mixed by a random matrix.
struct Mixture {
    Eigen::MatrixXd sources, mixing, mixed;
};
Mixture makeMixture(int N, std::uint64_t seed)
{
    std::mt19937_64 rng(seed);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    std::exponential_distribution<double> ex(1.0);
    Mixture m;
    m.sources.resize(4, N);
    for (int t = 0; t < N; ++t) {
        m.sources(0, t) = u(rng);                                   // uniform (sub-Gaussian)
        m.sources(1, t) = std::sin(0.05 * t + 0.3);                 // sinusoid (sub-Gaussian)
        m.sources(2, t) = (u(rng) < 0 ? -1 : 1) * ex(rng);          // Laplacian (super-Gaussian)
        const double e = ex(rng);
        m.sources(3, t) = e * e * e - 6.0;                          // heavy-tailed, skewed (super-Gaussian)
    }
    for (int i = 0; i < 4; ++i) {
        m.sources.row(i).array() -= m.sources.row(i).mean();
        m.sources.row(i) /= std::sqrt(m.sources.row(i).squaredNorm() / N);
    }
    m.mixing.resize(4, 4);
    for (int i = 0; i < 16; ++i)
        m.mixing(i) = u(rng);
    m.mixing += 0.5 * Eigen::MatrixXd::Identity(4, 4); // keep it well conditioned
    m.mixed = m.mixing * m.sources;
    return m;
}

} // namespace

class TestTrain : public QObject {
    Q_OBJECT
private slots:
    void whiteningGivesIdentityCovariance()
    {
        const Mixture m = makeMixture(3000, 1);
        const Whitening w = whiten(m.mixed);
        const Eigen::MatrixXd z = w.K * (m.mixed.colwise() - w.mean);
        const Eigen::MatrixXd cov = z * z.transpose() / double(z.cols());
        QVERIFY((cov - Eigen::MatrixXd::Identity(4, 4)).cwiseAbs().maxCoeff() < 1e-9);
        QVERIFY(z.rowwise().mean().cwiseAbs().maxCoeff() < 1e-9);
    }

    void pcaMatchesTheSvd_data()
    {
        QTest::addColumn<int>("dims");
        QTest::addColumn<int>("samples");
        QTest::newRow("few samples, many pixels (Gram)") << 50 << 8;
        QTest::newRow("many samples, few dims (covariance)") << 6 << 40;
    }
    void pcaMatchesTheSvd()
    {
        QFETCH(int, dims);
        QFETCH(int, samples);
        std::mt19937_64 rng(3);
        std::normal_distribution<double> n;
        Eigen::MatrixXd X(dims, samples);
        for (int i = 0; i < X.size(); ++i)
            X(i) = n(rng) * (1 + i % dims); // distinct variances per dimension
        const PcaResult a = pca(X);
        const Eigen::MatrixXd centred = X.colwise() - X.rowwise().mean();
        Eigen::JacobiSVD<Eigen::MatrixXd> svd(centred, Eigen::ComputeThinU);
        const int rank = std::min(dims, samples - 1);
        QCOMPARE(a.rank, rank);
        QCOMPARE(a.components.cols(), Eigen::Index(rank));
        for (int i = 0; i < rank; ++i) {
            QVERIFY(std::abs(a.variances[i] - svd.singularValues()[i] * svd.singularValues()[i] / samples) < 1e-9);
            QVERIFY(std::abs(std::abs(a.components.col(i).dot(svd.matrixU().col(i))) - 1.0) < 1e-8);
        }
        QVERIFY(std::abs(a.explained - 1.0) < 1e-12);
        PcaOptions capped;
        capped.maxComponents = 2;
        QCOMPARE(pca(X, capped).components.cols(), Eigen::Index(2));
        QVERIFY_THROWS_EXCEPTION(Error, pca(Eigen::MatrixXd::Ones(5, 4))); // rank 0
        QVERIFY_THROWS_EXCEPTION(Error, pca(Eigen::MatrixXd::Ones(5, 1))); // one sample
    }

    void fastIcaSeparates_data()
    {
        QTest::addColumn<IcaContrast>("contrast");
        QTest::addColumn<IcaOrthogonalization>("orth");
        for (auto c : {IcaContrast::LogCosh, IcaContrast::Exp, IcaContrast::Cube})
            for (auto o : {IcaOrthogonalization::Symmetric, IcaOrthogonalization::Deflation})
                QTest::newRow((std::string(icaContrastName(c)) +
                               (o == IcaOrthogonalization::Symmetric ? "/symmetric" : "/deflation"))
                                  .c_str())
                    << c << o;
    }
    void fastIcaSeparates()
    {
        QFETCH(IcaContrast, contrast);
        QFETCH(IcaOrthogonalization, orth);
        const Mixture m = makeMixture(5000, 42);
        FastIcaOptions o;
        o.contrast = contrast;
        o.orthogonalization = orth;
        o.seed = 9;
        const FastIcaResult r = fastIca(m.mixed, o);
        QCOMPARE(r.unmixing.rows(), Eigen::Index(4));
        const double amari = amariIndex(r.unmixing * m.mixing);
        qInfo("Amari index %.4f after %d iterations", amari, r.iterations);
        QVERIFY2(amari < 0.05, qPrintable(QString::number(amari)));
        // Sources come out with unit variance.
        const Eigen::VectorXd var = r.sources.rowwise().squaredNorm() / double(r.sources.cols());
        QVERIFY((var.array() - 1.0).abs().maxCoeff() < 1e-6);
    }

    void fastIcaIsDeterministic()
    {
        const Mixture m = makeMixture(2000, 5);
        FastIcaOptions o;
        o.seed = 123;
        const FastIcaResult a = fastIca(m.mixed, o), b = fastIca(m.mixed, o);
        QCOMPARE(a.iterations, b.iterations);
        QVERIFY((a.unmixing - b.unmixing).cwiseAbs().maxCoeff() == 0.0);
        o.seed = 124;
        const FastIcaResult c = fastIca(m.mixed, o);
        QVERIFY(amariIndex(c.unmixing * m.mixing) < 0.05); // another start finds the same sources
    }

    void fastIcaNeverReturnsUnconverged()
    {
        const Mixture m = makeMixture(2000, 5);
        FastIcaOptions o;
        o.maxIterations = 1;
        o.tolerance = 1e-12;
        try {
            fastIca(m.mixed, o);
            QFAIL("no error");
        } catch (const Error& e) {
            QVERIFY2(QString(e.what()).contains("did not converge"), e.what());
        }
        Eigen::MatrixXd bad = m.mixed;
        bad(1, 7) = std::numeric_limits<double>::quiet_NaN();
        QVERIFY_THROWS_EXCEPTION(Error, fastIca(bad));
        o = {};
        o.components = 9;
        QVERIFY_THROWS_EXCEPTION(Error, fastIca(m.mixed, o)); // more components than the rank
    }

    void backSubstitutionIsThePseudoInverse()
    {
        std::mt19937_64 rng(8);
        std::normal_distribution<double> n;
        Eigen::MatrixXd B(300, 12);
        for (int i = 0; i < B.size(); ++i)
            B(i) = n(rng);
        int rank = 0;
        const Eigen::MatrixXd M = backSubstitution(B, 1e-10, &rank);
        QCOMPARE(rank, 12);
        const Eigen::MatrixXd pinv = B.completeOrthogonalDecomposition().pseudoInverse();
        QVERIFY((M - pinv).cwiseAbs().maxCoeff() < 1e-10);
        // ĉ = M x is the least-squares solution of B c = x: compare with a QR solve and check the normal equations.
        Eigen::VectorXd x(300);
        for (int i = 0; i < 300; ++i)
            x[i] = n(rng);
        const Eigen::VectorXd c = M * x;
        const Eigen::VectorXd cQr = B.colPivHouseholderQr().solve(x);
        QVERIFY((c - cQr).cwiseAbs().maxCoeff() < 1e-10);
        QVERIFY((B.transpose() * (B * c - x)).cwiseAbs().maxCoeff() < 1e-9);

        // Rank-deficient B: a duplicated column is dropped from D⁺, and M is still the pseudo-inverse.
        Eigen::MatrixXd Bd = B;
        Bd.col(11) = Bd.col(3);
        const Eigen::MatrixXd Md = backSubstitution(Bd, 1e-10, &rank);
        QCOMPARE(rank, 11);
        QVERIFY((Md - Bd.completeOrthogonalDecomposition().pseudoInverse()).cwiseAbs().maxCoeff() < 1e-9);
        QVERIFY(Md.allFinite());
        QVERIFY_THROWS_EXCEPTION(Error, backSubstitution(Eigen::MatrixXd::Zero(10, 2)));
        QVERIFY_THROWS_EXCEPTION(Error, backSubstitution(Eigen::MatrixXd()));
    }

    void regionTrainingProducesAConsistentModel_data()
    {
        QTest::addColumn<int>("kind");
        QTest::newRow("ica") << int(BasisKind::Ica);
        QTest::newRow("pca") << int(BasisKind::Pca);
    }
    void regionTrainingProducesAConsistentModel()
    {
        QFETCH(int, kind);
        const RegionTrainingSet set = toySet();
        BasisOptions o;
        o.kind = BasisKind(kind);
        RegionTrainingReport rep;
        const RegionModel m = trainRegion(set, o, &rep);
        QCOMPARE(rep.samples, 30);
        QVERIFY(rep.components >= 2 && rep.components <= o.maxComponents);
        QVERIFY(rep.explained >= o.varianceToKeep || rep.components == o.maxComponents);
        QCOMPARE(m.B.rows(), Eigen::Index(256));
        const Eigen::Index k = m.components();
        // Noise whitening folds W = Σ'^(-1/2) into M: M B = W, symmetric positive definite, and the metric is I.
        const Eigen::MatrixXd W = m.M * m.B;
        QVERIFY((W - W.transpose()).cwiseAbs().maxCoeff() < 1e-8);
        QVERIFY(Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(W).eigenvalues().minCoeff() > 0);
        QVERIFY((m.gram - Eigen::MatrixXd::Identity(k, k)).cwiseAbs().maxCoeff() == 0.0);
        // Whitened, the rest samples' ĉ have second moment W Σ W with eigenvalues s / ((1 − λ) s + λ s̄) ≤ 1/(1 − λ)
        // (shrinkage toward the mean variance s̄) …
        const Eigen::MatrixXd rest = set.neutral.colwise() - m.neutralMean;
        const auto secondMoment = [&](const RegionModel& model) {
            const Eigen::MatrixXd c = model.M * rest;
            return Eigen::MatrixXd(c * c.transpose() / double(c.cols()));
        };
        const double top = Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(secondMoment(m)).eigenvalues().maxCoeff();
        QVERIFY2(top <= 1 / (1 - o.whiteningShrinkage) + 1e-9, qPrintable(QString::number(top)));
        // … and exactly the identity without shrinkage.
        BasisOptions unshrunk = o;
        unshrunk.whiteningShrinkage = 0;
        QVERIFY((secondMoment(trainRegion(set, unshrunk)) - Eigen::MatrixXd::Identity(k, k)).cwiseAbs().maxCoeff() < 1e-6);
        // Without whitening M is the pseudo-inverse of B (eq. 5) and the metric is BᵀB.
        BasisOptions plain = o;
        plain.whitenNoise = false;
        const RegionModel p = trainRegion(set, plain);
        QVERIFY((p.M * p.B - Eigen::MatrixXd::Identity(p.components(), p.components())).cwiseAbs().maxCoeff() < 1e-8);
        QVERIFY((p.gram - p.B.transpose() * p.B).cwiseAbs().maxCoeff() < 1e-8);
        QCOMPARE(m.entries.size(), std::size_t(2));
        QCOMPARE(m.entries[0].levels[14], 1.0);
        QVERIFY(m.gate.threshold > 0);
        // Same input and seed: bit-identical basis.
        const RegionModel again = trainRegion(set, o);
        QVERIFY((again.B - m.B).cwiseAbs().maxCoeff() == 0.0);
    }

    void degenerateTrainingInput()
    {
        const RegionTrainingSet good = toySet();
        auto expectError = [](const RegionTrainingSet& s, const char* fragment) {
            try {
                trainRegion(s);
                QFAIL(qPrintable(QString("no error for ") + fragment));
            } catch (const Error& e) {
                QVERIFY2(QString(e.what()).contains(fragment), e.what());
                QVERIFY2(QString(e.what()).contains("toy"), e.what()); // names the region
            }
        };
        RegionTrainingSet s = good;
        s.entries[1].samples.resize(256, 0);
        expectError(s, "empty X_i");
        s = good;
        s.neutral.resize(256, 0);
        expectError(s, "no neutral samples");
        s = good;
        s.entries.clear();
        expectError(s, "no muscles");
        s = good;
        s.entries.resize(1);
        s.entries[0].samples = s.entries[0].samples.leftCols(1).eval();
        expectError(s, "at least 2 training samples");
        s = good;
        s.rest = Eigen::MatrixXd::Zero(100, 3); // the region at rest sampled with another mask
        expectError(s, "rest samples have 100 pixels");
        s = good;
        s.rest = good.neutral;
        s.rest(0, 0) = std::nan("");
        expectError(s, "rest samples contain NaN");
        s = good;
        s.entries[0].samples(3, 2) = std::numeric_limits<double>::infinity();
        expectError(s, "NaN or Inf");
        s = good;
        s.entries[1].samples = Eigen::MatrixXd::Zero(100, 15);
        expectError(s, "pixels");
        s = good;
        s.entries[0].levels = Eigen::VectorXd::Constant(3, 0.5);
        expectError(s, "levels");
        s = good; // every sample equal to the neutral mean: rank 0
        const Eigen::VectorXd mean = s.neutral.rowwise().mean();
        for (auto& e : s.entries)
            e.samples = mean.replicate(1, e.samples.cols());
        expectError(s, "do not differ from neutral");

        // Rank-deficient S (each gesture repeats one frame) still trains, with k at most the rank.
        s = good;
        for (auto& e : s.entries)
            e.samples = e.samples.col(14).replicate(1, e.samples.cols()).eval();
        RegionTrainingReport rep;
        BasisOptions pcaOptions;
        pcaOptions.kind = BasisKind::Pca;
        const RegionModel m = trainRegion(s, pcaOptions, &rep);
        QCOMPARE(rep.rank, 2);
        QVERIFY(m.M.allFinite());
    }

private:
    static RegionTrainingSet toySet()
    {
        const ToyRegion region({16, 16}, 2, 4);
        std::mt19937_64 rng(2);
        return makeToyTrainingSet(region, 20, 15, 0.01, rng);
    }
    // The entries the neutral gate holds even on their own training frames (peak_over_gate ≤ 1): a lips-apart
    // entry is measured when the calibrated mouth opening drives its muscle, and only then (coart train says so,
    // the wizard's report then does not offer to redo its clip); an entry above its gate is not listed.
    void gatedEntriesKnowWhatTheOpeningReads()
    {
        ActorModel m;
        m.report = nlohmann::json::parse(R"({"regions": [
            {"region": "mouth-left", "entries": [
                {"entry": "smile-left", "clip": "smile", "muscles": [3], "peak_over_gate": 1.7},
                {"entry": "lips-apart-left", "clip": "mouth-open", "muscles": [10], "peak_over_gate": 0.6}]},
            {"region": "nose", "entries": [
                {"entry": "snarl", "clip": "snarl", "muscles": [5], "peak_over_gate": 0.9}]}]})");
        std::vector<GatedEntry> g = gatedEntries(m);
        QCOMPARE(g.size(), std::size_t(2));
        QCOMPARE(g[0].entry, std::string("lips-apart-left"));
        QCOMPARE(g[0].clip, std::string("mouth-open"));
        QCOMPARE(g[0].region, std::string("mouth-left"));
        QCOMPARE(g[0].peakOverGate, 0.6);
        QCOMPARE(g[1].entry, std::string("snarl"));
        QVERIFY(!g[0].measured && !g[1].measured); // no calibration: the markers aligner, an older model
        m.mouthCalibration.rest = 0.02;
        m.mouthCalibration.muscles = {{10, 0.2}};
        g = gatedEntries(m);
        QCOMPARE(g.size(), std::size_t(2));
        QVERIFY(g[0].measured);
        QVERIFY(!g[1].measured);
        QVERIFY(gatedEntries(ActorModel{}).empty());
    }
};

QTEST_APPLESS_MAIN(TestTrain)
#include "test_train.moc"
