// Project export beyond characters, through the `coart` CLI and the db functions the studio calls: a trained
// actor moved to another project as an actor pack (analysis there bit-identical), with or without its clips; the
// name clash, template mismatch and hostile packs refused with the project file unchanged byte for byte; "save a
// copy"; and the OpenFace-style curve columns.
#include "tests/support/CoartProcess.h"
#include "tests/support/ZipEntries.h"
#include "core/Error.h"
#include "core/analyze/OpenFaceCsv.h"
#include "core/model/TemplateJson.h"
#include "db/ActorModels.h"
#include "db/ActorPack.h"
#include "db/MatrixBlob.h"
#include "db/Project.h"

#include <nlohmann/json.hpp>

#include <QCryptographicHash>
#include <QFile>
#include <QJsonDocument>
#include <QJsonObject>
#include <QTemporaryDir>
#include <QtTest>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <string>

namespace {

namespace fs = std::filesystem;
using Run = coart::test::CliRun;
using coart::test::ZipEntries;

Run cli(const QStringList& args) { return coart::test::runCoart(args); }

QByteArray fileHash(const QString& file)
{
    QFile f(file);
    if (!f.open(QIODevice::ReadOnly))
        return {};
    return QCryptographicHash::hash(f.readAll(), QCryptographicHash::Sha256);
}

QByteArray fileBytes(const QString& file)
{
    QFile f(file);
    return f.open(QIODevice::ReadOnly) ? f.readAll() : QByteArray();
}

QJsonObject info(const QString& project)
{
    return QJsonDocument::fromJson(cli({"info", project, "--json"}).out).object();
}

bool sameModel(const coart::ActorModel& a, const coart::ActorModel& b)
{
    if (a.regions.size() != b.regions.size() || a.basis != b.basis ||
        coart::writeTemplateJson(a.faceTemplate) != coart::writeTemplateJson(b.faceTemplate) ||
        a.trainingParameters != b.trainingParameters || a.report != b.report ||
        a.normalisation.aligner != b.normalisation.aligner || a.normalisation.lighting != b.normalisation.lighting ||
        a.normalisation.canonicalSize != b.normalisation.canonicalSize ||
        a.normalisation.markerTransform != b.normalisation.markerTransform ||
        a.normalisation.smoothTransform != b.normalisation.smoothTransform)
        return false;
    for (std::size_t r = 0; r < a.regions.size(); ++r) {
        const auto &x = a.regions[r], &y = b.regions[r];
        // Exact equality, not a tolerance: the pack must carry every bit.
        if (x.region != y.region || x.neutralMean != y.neutralMean || x.B != y.B || x.M != y.M || x.gram != y.gram ||
            x.gate.threshold != y.gate.threshold || x.gate.neutralMean != y.gate.neutralMean ||
            x.gate.neutralStd != y.gate.neutralStd || x.entries.size() != y.entries.size())
            return false;
        for (std::size_t e = 0; e < x.entries.size(); ++e)
            if (x.entries[e].name != y.entries[e].name || x.entries[e].muscles != y.entries[e].muscles ||
                x.entries[e].phi != y.entries[e].phi || x.entries[e].levels != y.entries[e].levels ||
                x.entries[e].norms != y.entries[e].norms)
                return false;
    }
    return true;
}

QList<QByteArray> csvLines(const QString& file) { return fileBytes(file).trimmed().split('\n'); }

} // namespace

class TestActorPack : public QObject {
    Q_OBJECT
private:
    QTemporaryDir dir_;
    QString path(const QString& name) const { return dir_.filePath(name); }
    QString perf() const { return path("perf/performance.mkv"); }

    // One error line from coart naming `what`, and the project file unchanged.
    void expectRefused(const QStringList& args, const QString& project, const std::vector<QByteArray>& expected)
    {
        const QByteArray before = fileHash(project);
        QVERIFY(!before.isEmpty());
        const Run r = cli(args);
        QVERIFY2(r.code == 1, r.out.constData());
        QCOMPARE(r.err.trimmed().count('\n'), 0);
        for (const auto& e : expected)
            QVERIFY2(r.err.contains(e), (r.err + " lacks " + e).constData());
        QCOMPARE(fileHash(project), before);
    }

private slots:
    void initTestCase()
    {
        QVERIFY(dir_.isValid());
        QCOMPARE(cli({"synth", "session", "--identity", "5", "--seed", "3", "--markers", "--out", path("session")}).code, 0);
        QCOMPARE(cli({"synth", "performance", "--identity", "5", "--seed", "4", "--seconds", "2", "--markers", "--out",
                      path("perf")}).code, 0);
        QCOMPARE(cli({"new", path("a.coart")}).code, 0);
        const Run train = cli({"train", path("a.coart"), "--actor", "ann", "--session", path("session/manifest.json"),
                               "--folds", "0"});
        QVERIFY2(train.code == 0, train.err.constData());
        const Run exp = cli({"export", path("a.coart"), "--actor", "ann", "--out", path("ann.zip")});
        QVERIFY2(exp.code == 0, exp.err.constData());
    }

    void importedActorAnalysesIdentically()
    {
        QCOMPARE(cli({"new", path("b.coart")}).code, 0);
        const Run imp = cli({"import", path("ann.zip"), path("b.coart")});
        QVERIFY2(imp.code == 0, imp.err.constData());
        QVERIFY(imp.out.contains("imported actor \"ann\""));
        QCOMPARE(info(path("b.coart"))["models"].toInt(), 1);
        QCOMPARE(info(path("b.coart"))["clips"].toInt(), 0); // clips only with --with-clips

        // Every matrix and number of the model is the same, bit for bit.
        const auto a = coart::db::loadActorModel(coart::db::Project::open(path("a.coart").toStdString()), "ann");
        const auto b = coart::db::loadActorModel(coart::db::Project::open(path("b.coart").toStdString()), "ann");
        QVERIFY(sameModel(a, b));

        for (const char* columns : {"coart", "openface"}) {
            for (const char* p : {"a", "b"}) {
                const Run r = cli({"analyze", path(QString(p) + ".coart"), perf(), "--actor", "ann", "--columns", columns,
                                   "--out", path(QString("curves-%1-%2.csv").arg(p, columns))});
                QVERIFY2(r.code == 0, r.err.constData());
            }
            const QByteArray fromA = fileBytes(path(QString("curves-a-%1.csv").arg(columns)));
            QVERIFY(fromA.count('\n') == 61); // header + 2 s at 30 fps
            QCOMPARE(fileBytes(path(QString("curves-b-%1.csv").arg(columns))), fromA);
        }
    }

    void openFaceColumnsFollowTheMuscles()
    {
        const QList<QByteArray> coart = csvLines(path("curves-a-coart.csv"));
        const QList<QByteArray> of = csvLines(path("curves-a-openface.csv"));
        QCOMPARE(of.size(), coart.size());
        QCOMPARE(of[0], QByteArray("frame, face_id, timestamp, confidence, success, AU01_r, AU02_r, AU04_r, AU06_r, "
                                   "AU07_r, AU09_r, AU10_r, AU12_r, AU14_r, AU15_r, AU17_r, AU25_r, AU26_r, AU45_r, "
                                   "AU01_c, AU02_c, AU04_c, AU06_c, AU07_c, AU09_c, AU10_c, AU12_c, AU14_c, AU15_c, "
                                   "AU17_c, AU25_c, AU26_c, AU45_c"));
        const QList<QByteArray> names = coart[0].split(',');
        const int zl = int(names.indexOf("zygomaticus-major-left")), zr = int(names.indexOf("zygomaticus-major-right"));
        const int ment = int(names.indexOf("mentalis"));
        QVERIFY(zl > 0 && zr > 0 && ment > 0);
        int smiling = 0;
        for (qsizetype i = 1; i < of.size(); ++i) {
            const QList<QByteArray> c = coart[i].split(','), o = of[i].split(',');
            QCOMPARE(o.size(), 5 + 2 * 14); // 14 AUs with a muscle in the default template
            QCOMPARE(o[0].trimmed().toInt(), c[0].toInt() + 1);
            QCOMPARE(o[4].trimmed().toInt(), c[2].toInt());
            const double smile = std::max(c[zl].toDouble(), c[zr].toDouble());
            QVERIFY(std::abs(o[5 + 7].trimmed().toDouble() - 5 * smile) <= 0.0051);         // AU12_r
            if (std::abs(smile - 0.2) > 1e-4) // the CoArt CSV's 5 decimals cannot decide closer to the threshold
                QCOMPARE(o[5 + 14 + 7].trimmed().toDouble(), smile >= 0.2 ? 1.0 : 0.0); // AU12_c
            QVERIFY(std::abs(o[5 + 10].trimmed().toDouble() - 5 * c[ment].toDouble()) <= 0.0051); // AU17_r
            smiling += smile >= 0.2;
        }
        qInfo("%d of %lld frames with AU12 present", smiling, static_cast<long long>(of.size() - 1));
        // JSON cannot take OpenFace columns.
        QCOMPARE(cli({"analyze", path("a.coart"), perf(), "--actor", "ann", "--columns", "openface", "--out",
                      path("x.json")}).code, 1);
    }

    void openFaceCsvFromFrames()
    {
        const coart::FaceTemplate t = coart::defaultTemplate();
        coart::CurveFrame f;
        f.frame = 9;
        f.time = 0.3;
        f.analysis.levels.assign(t.muscles.size(), 0.0);
        f.analysis.levels[static_cast<std::size_t>(t.muscleIndex("zygomaticus-major-left"))] = 0.4;
        f.analysis.levels[static_cast<std::size_t>(t.muscleIndex("zygomaticus-major-right"))] = 0.7;
        f.analysis.levels[static_cast<std::size_t>(t.muscleIndex("frontalis-centre"))] = 0.1;
        f.analysis.levels[static_cast<std::size_t>(t.muscleIndex("lips-apart-right"))] = 0.6; // AU25 = the larger side
        f.analysis.levels[static_cast<std::size_t>(t.muscleIndex("lips-apart-left"))] = 0.2;
        f.analysis.levels[static_cast<std::size_t>(t.muscleIndex("jaw-drop"))] = 0.3;         // AU26
        f.analysis.regions.resize(t.regions.size());
        for (auto& r : f.analysis.regions)
            r.confidence = 0.5;
        f.analysis.regions[0].confidence = 0.95; // mean (0.95 + 8 * 0.5) / 9 = 0.55
        coart::CurveFrame lost = f;
        lost.frame = 10;
        lost.analysis.found = false;
        coart::OpenFaceCsvOptions o;
        o.presenceThreshold = 0.5;
        const QList<QByteArray> lines = QByteArray::fromStdString(coart::curvesToOpenFaceCsv(t, {f, lost}, o)).split('\n');
        // AU01 … AU45 intensities (AU12 3.50, AU25 3.00, AU26 1.50), then presence at 0.5 (AU12, AU25).
        QCOMPARE(lines[1], QByteArray("10, 0, 0.300, 0.55, 1, 0.50, 0.00, 0.00, 0.00, 0.00, 0.00, 0.00, 3.50, 0.00, "
                                      "0.00, 0.00, 3.00, 1.50, 0.00, 0.00, 0.00, 0.00, 0.00, 0.00, 0.00, 0.00, 1.00, "
                                      "0.00, 0.00, 0.00, 1.00, 0.00, 0.00"));
        QVERIFY(lines[2].startsWith("11, 0, 0.300, 0.00, 0, 0.50,"));
        o.presence = false;
        QCOMPARE(QByteArray::fromStdString(coart::curvesToOpenFaceCsv(t, {f}, o)).split('\n')[0].count(','), 5 + 14 - 1);
        // A template without FACS muscles has no AU columns to write.
        coart::FaceTemplate other = t;
        for (auto& m : other.muscles)
            m.name = "x-" + m.name;
        QVERIFY(coart::openFaceColumns(other).empty());
        QVERIFY_THROWS_EXCEPTION(coart::Error, coart::writeOpenFaceCsvFile(path("none.csv").toStdString(), other, {f}));
    }

    void clipsTravelWhenAsked()
    {
        const Run exp = cli({"export", path("a.coart"), "--actor", "ann", "--with-clips", "--out", path("ann-clips.zip")});
        QVERIFY2(exp.code == 0, exp.err.constData());
        QCOMPARE(cli({"new", path("c.coart")}).code, 0);
        const Run imp = cli({"import", path("ann-clips.zip"), path("c.coart")});
        QVERIFY2(imp.code == 0, imp.err.constData());
        QCOMPARE(info(path("c.coart"))["clips"].toInt(), info(path("a.coart"))["clips"].toInt());
        QCOMPARE(info(path("c.coart"))["sessions"].toInt(), 1);
        const auto a = coart::db::Project::open(path("a.coart").toStdString(), coart::db::Project::Access::ReadOnly);
        const auto c = coart::db::Project::open(path("c.coart").toStdString(), coart::db::Project::Access::ReadOnly);
        const auto ca = a.clips().listAll(), cc = c.clips().listAll();
        QCOMPARE(cc.size(), ca.size());
        QVERIFY(!ca.empty());
        for (std::size_t i = 0; i < ca.size(); ++i) {
            QCOMPARE(cc[i].name, ca[i].name);
            QCOMPARE(cc[i].gesture, ca[i].gesture);
            QCOMPARE(cc[i].sourceFile, ca[i].sourceFile);
            QCOMPARE(cc[i].video.frameCount, ca[i].video.frameCount);
            QVERIFY(c.clips().media(cc[i].id) == a.clips().media(ca[i].id));
            QCOMPARE(c.clips().ranges(cc[i].id).size(), a.clips().ranges(ca[i].id).size());
        }
    }

    // What the studio's progress bar sees: fractions from 0 to 1, never going back, one step at least per clip.
    void progressIsReported()
    {
        const auto check = [](const std::vector<double>& seen, std::size_t minimum) {
            QVERIFY2(seen.size() >= minimum, qPrintable(QString::number(seen.size())));
            QCOMPARE(seen.front(), 0.0);
            QCOMPARE(seen.back(), 1.0);
            QVERIFY(std::is_sorted(seen.begin(), seen.end()));
        };
        const auto a = coart::db::Project::open(path("a.coart").toStdString(), coart::db::Project::Access::ReadOnly);
        const std::size_t clips = a.clips().listAll().size();
        std::vector<double> exported, imported;
        coart::db::ActorPackExportOptions eo;
        eo.withClips = true;
        eo.progress = [&](double f) { exported.push_back(f); };
        coart::db::exportActorPack(a, "ann", path("progress.zip").toStdString(), eo);
        check(exported, clips + 2);
        QCOMPARE(cli({"new", path("progress.coart")}).code, 0);
        auto p = coart::db::Project::open(path("progress.coart").toStdString());
        coart::db::ActorPackImportOptions io;
        io.progress = [&](double f) { imported.push_back(f); };
        QCOMPARE(coart::db::importActorPack(p, path("progress.zip").toStdString(), io), std::string("ann"));
        check(imported, 2 * clips + 2);
        QCOMPARE(p.clips().listAll().size(), clips);
    }

    void nameClashAndRename()
    {
        expectRefused({"import", path("ann.zip"), path("b.coart")}, path("b.coart"),
                      {"already an actor \"ann\"", "--rename"});
        const Run r = cli({"import", path("ann.zip"), path("b.coart"), "--rename", "bob"});
        QVERIFY2(r.code == 0, r.err.constData());
        QCOMPARE(info(path("b.coart"))["actors"].toInt(), 2);
        const auto b = coart::db::Project::open(path("b.coart").toStdString(), coart::db::Project::Access::ReadOnly);
        QVERIFY(sameModel(coart::db::loadActorModel(b, "ann"), coart::db::loadActorModel(b, "bob")));
        QCOMPARE(coart::db::loadActorModel(b, "bob").actor, std::string("bob"));
        // --rename means nothing to a character pack.
        QCOMPARE(cli({"import", path("ann.zip"), path("b.coart"), "--rename", "bob"}).code, 1);
    }

    void templateMismatchIsRefused()
    {
        nlohmann::json t = coart::templateToJson(coart::defaultTemplate());
        t["name"] = "renamed-chin";
        t["muscles"][15]["name"] = "chin-raiser";
        std::ofstream(path("t.json").toStdString()) << t.dump();
        QCOMPARE(cli({"new", path("d.coart"), "--template", path("t.json")}).code, 0);
        expectRefused({"import", path("ann.zip"), path("d.coart")}, path("d.coart"),
                      {"ann.zip", "does not match the project's template \"renamed-chin\"",
                       "muscle 15 is \"mentalis\", the project's is \"chin-raiser\""});
        // Same muscles, a region by another name.
        nlohmann::json r = coart::templateToJson(coart::defaultTemplate());
        r["name"] = "snout";
        for (auto& region : r["regions"])
            if (region["name"] == "nose")
                region["name"] = "snout";
        std::ofstream(path("r.json").toStdString()) << r.dump();
        QCOMPARE(cli({"new", path("e.coart"), "--template", path("r.json")}).code, 0);
        expectRefused({"import", path("ann.zip"), path("e.coart")}, path("e.coart"),
                      {"region \"nose\" is not in the project's template"});
    }

    void hostilePacksAreRefused()
    {
        const QString victim = path("victim.coart");
        QCOMPARE(cli({"new", victim}).code, 0);
        const ZipEntries good = coart::test::readZip(path("ann.zip").toStdString());
        const std::string b = "models/0/regions/0/B.camx";
        struct Case {
            const char* name;
            std::function<void(ZipEntries&)> change;
            std::vector<QByteArray> expected;
        };
        const std::vector<Case> cases = {
            {"bad crc",
             [&](ZipEntries& e) { auto& m = coart::test::zipEntry(e, b); m[m.size() - 3] ^= 0x40; },
             {"entry \"" + QByteArray::fromStdString(b) + "\"", "checksum mismatch"}},
            {"wrong shape",
             [&](ZipEntries& e) { coart::test::zipEntry(e, b) = coart::db::encodeMatrix(Eigen::MatrixXd::Ones(3, 2)); },
             {"entry \"" + QByteArray::fromStdString(b) + "\"", "region \"forehead-left\"", "3 x 2"}},
            {"traversal",
             [](ZipEntries& e) { e.emplace_back("models/../../evil.camx", coart::test::bytesOf("x")); },
             {"entry \"models/../../evil.camx\"", "path traversal"}},
            {"missing matrix",
             [&](ZipEntries& e) {
                 e.erase(std::find_if(e.begin(), e.end(), [&](const auto& x) { return x.first == b; }));
             },
             {"entry \"" + QByteArray::fromStdString(b) + "\" is not in the pack"}},
            {"bad version",
             [](ZipEntries& e) {
                 auto& m = coart::test::zipEntry(e, "manifest.json");
                 auto j = nlohmann::json::parse(m.begin(), m.end());
                 j["version"] = 7;
                 m = coart::test::bytesOf(j.dump());
             },
             {"manifest.json: unsupported version 7"}},
            {"absurd size",
             [](ZipEntries& e) {
                 auto& m = coart::test::zipEntry(e, "manifest.json");
                 auto j = nlohmann::json::parse(m.begin(), m.end());
                 j["models"][0]["regions"][0]["dimension"] = 1LL << 40;
                 m = coart::test::bytesOf(j.dump());
             },
             {"region \"forehead-left\": implausible size"}},
        };
        for (const Case& c : cases) {
            ZipEntries e = good;
            c.change(e);
            const QString bad = path(QString("bad-%1.zip").arg(c.name).replace(' ', '-'));
            coart::test::writeZip(bad.toStdString(), e);
            std::vector<QByteArray> expected = c.expected;
            expected.push_back("coart import: " + bad.toUtf8() + ": ");
            expectRefused({"import", bad, victim}, victim, expected);
        }
        QCOMPARE(info(victim)["actors"].toInt(), 0);
    }

    // A failure inside the import's transaction (here: the project's size quota, as a full disk) rolls everything
    // back: the file is byte-identical afterwards.
    void failedImportLeavesTheFileUnchanged()
    {
        const QString project = path("quota.coart");
        QCOMPARE(cli({"new", project}).code, 0);
        const QByteArray before = fileHash(project);
        {
            auto p = coart::db::Project::open(project.toStdString());
            p.setSizeLimit(static_cast<long long>(QFileInfo(project).size()) + 64 * 1024);
            QVERIFY(QFile::exists(path("ann-clips.zip")));
            QString why;
            try {
                coart::db::importActorPack(p, path("ann-clips.zip").toStdString());
            } catch (const coart::Error& e) {
                why = e.what();
            }
            QVERIFY2(why.contains("size limit"), qPrintable(why));
            QVERIFY(!p.actors().find("ann"));
        }
        QCOMPARE(fileHash(project), before);
    }

    void saveACopy()
    {
        const Run r = cli({"export", path("a.coart"), "--copy", path("a-copy.coart")});
        QVERIFY2(r.code == 0, r.err.constData());
        const QJsonObject a = info(path("a.coart")), copy = info(path("a-copy.coart"));
        for (const char* k : {"actors", "sessions", "clips", "models", "characters"})
            QCOMPARE(copy[k].toInt(), a[k].toInt());
        QCOMPARE(copy["integrity"].toString(), QString("ok"));
        expectRefused({"export", path("a.coart"), "--copy", path("a.coart")}, path("a.coart"), {"is the project itself"});
        expectRefused({"export", path("a.coart"), "--copy", path("a-copy.coart")}, path("a-copy.coart"),
                      {"already exists"});
        // A pack never replaces the project it comes from.
        expectRefused({"export", path("a.coart"), "--actor", "ann", "--out", path("a.coart")}, path("a.coart"),
                      {"is the project itself"});
        // Exactly one of --character, --actor, --copy.
        const Run both = cli({"export", path("a.coart"), "--actor", "ann", "--copy", path("z.coart")});
        QVERIFY(both.code != 0);
        QVERIFY2(both.err.contains("excludes"), both.err.constData());
        QVERIFY(!QFile::exists(path("z.coart")));
        QCOMPARE(cli({"export", path("a.coart")}).code, 1);
    }
};

QTEST_GUILESS_MAIN(TestActorPack)
#include "test_actorpack.moc"
