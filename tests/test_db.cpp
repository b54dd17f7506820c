// db: the project file — round trips of every stored type, migrations, untrusted and damaged files, a full disk,
// "save a copy", and the `coart new` / `coart info` commands.
#include "core/toy/ToyFixtures.h"
#include "tests/support/CoartProcess.h"

#include "core/Error.h"
#include "core/io/Base64.h"
#include "core/io/VideoProbe.h"
#include "core/io/ZipArchive.h"
#include "core/model/RegionMask.h"
#include "core/model/TemplateJson.h"
#include "core/render/CharacterCodec.h"
#include "db/ActorPack.h"
#include "db/CharacterTransfer.h"
#include "db/MatrixBlob.h"
#include "db/ModelStore.h"
#include "db/Project.h"
#include "db/Schema.h"
#include "db/Sqlite.h"

#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/videoio.hpp>

#include <QProcess>
#include <QTemporaryDir>
#include <QtTest>

#include <chrono>
#include <fstream>
#include <future>
#include <random>
#include <thread>

using namespace coart;
using namespace coart::db;
namespace fs = std::filesystem;

namespace {

fs::path in(const QTemporaryDir& dir, const char* name) { return fs::path(dir.path().toStdString()) / name; }

// Runs `f`, expecting a coart::Error whose message contains every one of `parts`.
template <typename F>
QString expectError(F f, std::initializer_list<std::string> parts)
{
    try {
        f();
    } catch (const Error& e) {
        const std::string msg = e.what();
        for (const auto& p : parts)
            if (msg.find(p) == std::string::npos)
                return QString::fromStdString("message \"" + msg + "\" lacks \"" + p + "\"");
        return {};
    }
    return "no coart::Error thrown";
}

void writeBytes(const fs::path& file, const std::vector<char>& bytes)
{
    std::ofstream out(file, std::ios::binary | std::ios::trunc);
    out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
}

std::string fileBytes(const fs::path& file)
{
    std::ifstream in(file, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

std::vector<char> randomBytes(std::size_t n, std::uint64_t seed)
{
    std::mt19937_64 rng(seed);
    std::vector<char> v(n);
    for (auto& c : v)
        c = static_cast<char>(rng() & 0xff);
    return v;
}

// A closed project with an actor, a session, a clip, a model and a character: a realistic file to damage.
void makeFilledProject(const fs::path& file, const fs::path& video)
{
    Project p = Project::create(file);
    const long long actor = p.actors().add("ann");
    const long long session = p.actors().addSession(actor, "monday");
    testing::writeToyVideo(video, 10);
    p.clips().import(session, "smile", "smile", video, probeVideo(video));
    p.models().save(actor, "default", testing::toyActorModel("ann"));
    p.characters().save(testing::toyCharacter("fox"));
}

bool sameMatrix(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b)
{
    return a.rows() == b.rows() && a.cols() == b.cols() && a == b;
}

using Run = coart::test::CliRun;

Run coartCli(const QStringList& args) { return coart::test::runCoart(args); }

} // namespace

class TestDb : public QObject {
    Q_OBJECT
private slots:
    void createOpenAndSettings()
    {
        QTemporaryDir dir;
        const fs::path file = in(dir, "a.coart");
        FaceTemplate t = defaultTemplate();
        t.name = "studio-7";
        {
            Project p = Project::create(file, t);
            QCOMPARE(p.schemaVersion(), currentSchemaVersion());
            p.setSetting("lighting", "laplacian");
            p.setSetting("lighting", "dog");
            p.setSetting("aligner", "markers");
            p.removeSetting("aligner");
        }
        Project p = Project::open(file);
        QCOMPARE(p.faceTemplate().name, std::string("studio-7"));
        QCOMPARE(writeTemplateJson(p.faceTemplate()), writeTemplateJson(t));
        QCOMPARE(p.setting("lighting").value_or(""), std::string("dog"));
        QVERIFY(!p.setting("aligner"));
        QCOMPARE(p.settings().size(), std::size_t(1));
        const ProjectInfo i = p.info();
        QCOMPARE(i.integrity, std::string("ok"));
        QCOMPARE(i.actors + i.clips + i.models + i.characters + i.takes, 0LL);
        QCOMPARE(p.connection().scalar("PRAGMA application_id"), static_cast<long long>(kApplicationId));
        Statement mode(p.connection(), "PRAGMA journal_mode");
        QVERIFY(mode.step());
        QCOMPARE(mode.getText(0), std::string("wal"));
        QCOMPARE(p.connection().scalar("PRAGMA foreign_keys"), 1LL);
        QCOMPARE(p.connection().scalar("PRAGMA trusted_schema"), 0LL);
        // Never written over.
        QVERIFY2(expectError([&] { Project::create(file); }, {file.string(), "already exists"}).isEmpty(), "");
    }

    void readOnlyOpenRefusesWritesAndLeavesNoFilesBehind()
    {
        QTemporaryDir dir;
        const fs::path file = in(dir, "a.coart");
        Project::create(file).setSetting("lighting", "dog");
        auto sidecars = [&] { return fs::exists(file.string() + "-wal") || fs::exists(file.string() + "-shm"); };
        QVERIFY(!sidecars());
        {
            const Project p = Project::open(file, Project::Access::ReadOnly);
            QCOMPARE(p.setting("lighting").value_or(""), std::string("dog"));
            QVERIFY2(expectError([&] { p.connection().exec("INSERT INTO settings (key, value) VALUES ('x', 'y')"); },
                                 {file.string(), "read-only"}).isEmpty(), "");
        }
        // A read-only look (coart info, analyze, export …) leaves the user's folder as it found it.
        QVERIFY(!sidecars());
        QVERIFY(!Project::open(file).setting("x"));
    }

    void actorsAndSessions()
    {
        QTemporaryDir dir;
        Project p = Project::create(in(dir, "a.coart"));
        ActorStore actors = p.actors();
        const long long ann = actors.add("ann", "left-handed");
        const long long bob = actors.add("bob");
        QString why = expectError([&] { actors.add("ann"); }, {"ann", "already exists"});
        QVERIFY2(why.isEmpty(), qPrintable(why));
        QVERIFY2(expectError([&] { actors.add(""); }, {"empty"}).isEmpty(), "");
        actors.rename(bob, "bea");
        QCOMPARE(actors.get(bob).name, std::string("bea"));
        QVERIFY(!actors.find("bob"));
        QCOMPARE(actors.find("ann")->notes, std::string("left-handed"));
        QCOMPARE(actors.list().size(), std::size_t(2));
        const long long s1 = actors.addSession(ann, "monday");
        actors.addSession(ann, "tuesday");
        QVERIFY2(expectError([&] { actors.addSession(ann, "monday"); }, {"ann", "monday"}).isEmpty(), "");
        QCOMPARE(actors.sessions(ann).size(), std::size_t(2));
        QCOMPARE(actors.findSession(ann, "monday")->id, s1);
        // Deleting an actor takes its sessions, clips and models with it, in one transaction.
        QTemporaryDir media;
        testing::writeToyVideo(in(media, "n.mkv"), 5);
        p.clips().import(s1, "neutral", "neutral", in(media, "n.mkv"), probeVideo(in(media, "n.mkv")));
        p.models().save(ann, "m", testing::toyActorModel("ann"));
        actors.remove(ann);
        QCOMPARE(p.info().sessions, 0LL);
        QCOMPARE(p.info().clips, 0LL);
        QCOMPARE(p.info().models, 0LL);
        QVERIFY2(expectError([&] { actors.get(ann); }, {"no actor"}).isEmpty(), "");
    }

    void clipMediaIsStoredInside()
    {
        QTemporaryDir dir;
        const fs::path video = in(dir, "smile.mkv");
        testing::writeToyVideo(video, 12, {64, 48}, 25);
        Project p = Project::create(in(dir, "a.coart"));
        const long long session = p.actors().addSession(p.actors().add("ann"), "s");
        const long long id = p.clips().import(session, "smile", "smile", video, probeVideo(video));
        fs::remove(video); // the project holds the media now
        const Clip c = p.clips().get(id);
        QCOMPARE(c.video.frameCount, 12);
        QCOMPARE(c.video.size, cv::Size(64, 48));
        QCOMPARE(c.video.fps, 25.0);
        QCOMPARE(c.sourceFile, std::string("smile.mkv"));
        QCOMPARE(c.mediaBytes, static_cast<long long>(p.clips().media(id).size()));
        const fs::path out = in(dir, "out.mkv");
        p.clips().exportMedia(id, out);
        cv::VideoCapture cap(out.string(), cv::CAP_FFMPEG);
        QVERIFY(cap.isOpened());
        int frames = 0;
        for (cv::Mat f; cap.read(f);)
            ++frames;
        QCOMPARE(frames, 12);
        QVERIFY2(expectError([&] { p.clips().import(session, "smile", "smile", out, probeVideo(out)); }, {"already has a clip"}).isEmpty(), "");
        QVERIFY2(expectError([&] { probeVideo(in(dir, "missing.mkv")); }, {"missing.mkv", "cannot open as a video"}).isEmpty(), "");
        QVERIFY2(expectError([&] { p.clips().import(session, "x", "smile", in(dir, "missing.mkv"), VideoInfo{1, 30, {8, 8}}); }, {"missing.mkv", "cannot read"}).isEmpty(), "");
        // Bounded-gesture ranges: the manual one overrides the automatic one.
        p.clips().setRange({id, "smile", GestureRange::Kind::Automatic, 2, 8});
        QCOMPARE(p.clips().effectiveRange(id, "smile")->peakFrame, 8);
        p.clips().setRange({id, "smile", GestureRange::Kind::Manual, 3, 9});
        p.clips().setRange({id, "smile", GestureRange::Kind::Manual, 3, 10});
        QCOMPARE(p.clips().ranges(id).size(), std::size_t(2));
        QCOMPARE(p.clips().effectiveRange(id, "smile")->peakFrame, 10);
        p.clips().removeRange(id, "smile", GestureRange::Kind::Manual);
        QCOMPARE(p.clips().effectiveRange(id, "smile")->peakFrame, 8);
        QVERIFY2(expectError([&] { p.clips().setRange({id, "smile", GestureRange::Kind::Manual, 5, 12}); },
                             {"smile", "not inside its 12 frames"}).isEmpty(), "");
        // Damaged media is detected on the way out.
        Statement(p.connection(), "UPDATE clips SET media_crc32 = media_crc32 + 1 WHERE id = ?1").bind(1, id).run();
        QVERIFY2(expectError([&] { p.clips().media(id); }, {"smile", "damaged"}).isEmpty(), "");
    }

    void modelRoundTripAndReplace()
    {
        QTemporaryDir dir;
        Project p = Project::create(in(dir, "a.coart"));
        const long long ann = p.actors().add("ann");
        ActorModel m1 = testing::toyActorModel("ann", 16, 1);
        m1.proposedTemplate = m1.faceTemplate; // proposed masks are stored as an explicit-mask template
        m1.proposedTemplate.regions[2].mask = regionMask(m1.faceTemplate.regions[2], m1.faceTemplate.canonicalSize);
        m1.normalisation = {"markers", "laplacian", "similarity", false, {}, {160, 200}};
        const long long id = p.models().save(ann, "default", m1);
        const ActorModel back = p.models().load(id);
        QCOMPARE(back.actor, std::string("ann"));
        QCOMPARE(back.normalisation.aligner, std::string("markers"));
        QCOMPARE(back.normalisation.lighting, std::string("laplacian"));
        QCOMPARE(back.normalisation.markerTransform, std::string("similarity"));
        QCOMPARE(back.normalisation.smoothTransform, false);
        QCOMPARE(back.normalisation.canonicalSize, cv::Size(160, 200));
        QCOMPARE(back.regions.size(), m1.regions.size());
        QCOMPARE(back.trainingParameters, m1.trainingParameters);
        QCOMPARE(writeTemplateJson(back.faceTemplate), writeTemplateJson(m1.faceTemplate));
        for (std::size_t r = 0; r < m1.regions.size(); ++r) {
            const RegionModel &a = m1.regions[r], &b = back.regions[r];
            QCOMPARE(b.region, a.region);
            QVERIFY(sameMatrix(a.B, b.B) && sameMatrix(a.M, b.M) && sameMatrix(a.gram, b.gram));
            QVERIFY(sameMatrix(a.neutralMean, b.neutralMean));
            QCOMPARE(b.gate.threshold, a.gate.threshold);
            QCOMPARE(b.entries.size(), a.entries.size());
            for (std::size_t e = 0; e < a.entries.size(); ++e) {
                QVERIFY(sameMatrix(a.entries[e].phi, b.entries[e].phi));
                QVERIFY(sameMatrix(a.entries[e].levels, b.entries[e].levels));
                QVERIFY(a.entries[e].norms.size() > 0 && sameMatrix(a.entries[e].norms, b.entries[e].norms));
                QCOMPARE(b.entries[e].muscles, a.entries[e].muscles);
            }
        }
        QCOMPARE(writeTemplateJson(back.proposedTemplate), writeTemplateJson(m1.proposedTemplate));
        // Replacing keeps the id and swaps the content as a whole.
        const ActorModel m2 = testing::toyActorModel("ann", 12, 2);
        QCOMPARE(p.models().save(ann, "default", m2), id);
        QCOMPARE(p.models().list(ann).size(), std::size_t(1));
        QVERIFY(sameMatrix(p.models().load(id).regions[4].B, m2.regions[4].B));
        QCOMPARE(p.models().find(ann, "default")->regions, 9);
        // An invalid model is refused before anything is written.
        ActorModel bad = m2;
        bad.regions[2].M.resize(1, 1);
        QVERIFY2(expectError([&] { p.models().save(ann, "bad", bad); }, {"shapes disagree"}).isEmpty(), "");
        QVERIFY(!p.models().find(ann, "bad"));
        p.models().remove(id);
        QVERIFY(p.models().list().empty());
    }

    void normalisationOfOlderModels()
    {
        // Every setting is written; models stored before a setting existed read back as they were trained.
        NormalisationSettings n{"markers", "dog", "affine", false, {}, {160, 200}};
        const nlohmann::json j = normalisationToJson(n);
        QCOMPARE(j["transform_smoothing"].get<std::string>(), std::string("none"));
        QCOMPARE(j["marker_transform"].get<std::string>(), std::string("affine"));
        nlohmann::json old = j;
        old.erase("transform_smoothing");
        old.erase("marker_transform");
        const NormalisationSettings back = normalisationFromJson(old);
        QCOMPARE(back.smoothTransform, true);                       // filtered, as every aligner once was
        QCOMPARE(back.markerTransform, std::string("similarity")); // the transform before affine came
        nlohmann::json bad = j;
        bad["transform_smoothing"] = "kalman";
        QVERIFY2(expectError([&] { normalisationFromJson(bad); }, {"transform smoothing", "kalman"}).isEmpty(), "");
        bad["transform_smoothing"] = ""; // once read as one-euro
        QVERIFY2(expectError([&] { normalisationFromJson(bad); }, {"transform smoothing \"\" unknown"}).isEmpty(), "");
        bad["marker_transform"] = "projective";
        bad["transform_smoothing"] = "none";
        QVERIFY2(expectError([&] { normalisationFromJson(bad); }, {"marker transform", "projective"}).isEmpty(), "");
        // The landmarks' neutral reference is a PNG blob of its own beside the settings (schema version 5); one
        // inlined as base64, as project files before version 5 and version-1 actor packs hold it, is still read,
        // bit for bit, and a damaged or wrong-sized one is refused.
        QVERIFY(!j.contains("neutral_reference_png") && !hasNeutralReference(j));
        NormalisationSettings r = n;
        r.aligner = "landmarks";
        r.reference = cv::Mat(200, 160, CV_8UC1);
        cv::randu(r.reference, 0, 256);
        std::vector<unsigned char> png;
        QVERIFY(cv::imencode(".png", r.reference, png));
        nlohmann::json rj = normalisationToJson(r);
        QVERIFY(!hasNeutralReference(rj));
        rj["neutral_reference_png"] = encodeBase64(png);
        QVERIFY(hasNeutralReference(rj));
        QCOMPARE(cv::norm(normalisationFromJson(rj).reference, r.reference, cv::NORM_INF), 0.0);
        nlohmann::json damaged = rj;
        damaged["neutral_reference_png"] = "not*base64";
        QVERIFY2(expectError([&] { normalisationFromJson(damaged); }, {"base64"}).isEmpty(), "");
        std::vector<unsigned char> smallPng;
        QVERIFY(cv::imencode(".png", cv::Mat(10, 10, CV_8UC1, cv::Scalar(7)), smallPng));
        nlohmann::json wrongSize = rj;
        wrongSize["neutral_reference_png"] = encodeBase64(smallPng);
        QVERIFY2(expectError([&] { normalisationFromJson(wrongSize); }, {"canonical size"}).isEmpty(), "");
        // Through the store, the reference is a blob and comes back bit for bit.
        QTemporaryDir dir;
        Project p = Project::create(in(dir, "a.coart"));
        ActorModel m = testing::toyActorModel("ann");
        m.normalisation = r;
        const long long id = p.models().save(p.actors().add("ann"), "default", m);
        QVERIFY(p.models().get(id).hasReference);
        QCOMPARE(cv::norm(p.models().load(id).normalisation.reference, r.reference, cv::NORM_INF), 0.0);
        QCOMPARE(p.connection().scalar("SELECT count(*) FROM model_blobs WHERE name = 'neutral_reference.png'"), 1LL);
        Statement(p.connection(), "UPDATE model_blobs SET data = ?1 WHERE name = 'neutral_reference.png'")
            .bindBlob(1, std::vector<std::uint8_t>(smallPng.begin(), smallPng.end()))
            .run();
        QVERIFY2(expectError([&] { p.models().load(id); }, {"a.coart", "neutral reference", "canonical size"}).isEmpty(), "");
    }

    // One codec per model (db/ActorModelCodec.h): the store's document and blobs and the actor pack's manifest entry
    // and zip entries are the same bytes, and a model comes back identical through either, field for field.
    void modelCodecIsShared()
    {
        QTemporaryDir dir;
        ActorModel m = testing::toyActorModel("ann", 12, 4);
        m.proposedTemplate = m.faceTemplate;
        m.proposedTemplate.name = "proposed";
        m.normalisation.aligner = "landmarks";
        m.normalisation.reference = cv::Mat(200, 160, CV_8UC1);
        cv::randu(m.normalisation.reference, 0, 256);
        m.report = {{"accuracy", 0.5}, {"weak", {"smile"}}};
        // lips-apart-left/-right, jaw-drop; the smile's left side explains an opening of 0.2
        m.mouthCalibration = {0.05, 0.01, {{16, 0.40}, {17, 0.42}, {18, 0.5}}, {{9, 0.2}}};
        const EncodedModel original = encodeActorModel(m);
        QVERIFY(original.document.contains("mouth_opening"));
        const auto same = [](const EncodedModel& a, const EncodedModel& b, const std::string& prefix) {
            if (a.document.dump() != b.document.dump())
                return QString::fromStdString("documents differ:\n" + a.document.dump().substr(0, 300) + "\n" +
                                              b.document.dump().substr(0, 300));
            if (a.blobs.size() != b.blobs.size())
                return QString("blob counts differ");
            for (std::size_t i = 0; i < a.blobs.size(); ++i)
                if (prefix + a.blobs[i].name != b.blobs[i].name || a.blobs[i].bytes != b.blobs[i].bytes)
                    return QString::fromStdString("blob " + a.blobs[i].name + " differs");
            return QString();
        };
        Project p = Project::create(in(dir, "a.coart"));
        const long long id = p.models().save(p.actors().add("ann"), "default", m);
        QString why = same(original, encodeActorModel(p.models().load(id)), "");
        QVERIFY2(why.isEmpty(), qPrintable("store: " + why));
        // The store holds exactly the codec's document and blobs.
        EncodedModel stored;
        {
            Statement s(p.connection(), "SELECT document FROM models WHERE id = ?1");
            s.bind(1, id).step();
            stored.document = nlohmann::json::parse(s.getText(0));
            Statement b(p.connection(), "SELECT name, data FROM model_blobs WHERE model_id = ?1");
            b.bind(1, id);
            while (b.step())
                for (const NamedBlob& o : original.blobs)
                    if (o.name == b.getText(0))
                        QVERIFY2(o.bytes == b.getBlob(1), qPrintable(QString::fromStdString(o.name)));
            QCOMPARE(p.connection().scalar("SELECT count(*) FROM model_blobs WHERE model_id = " + std::to_string(id)),
                     static_cast<long long>(original.blobs.size()));
        }
        QCOMPARE(stored.document.dump(), original.document.dump());
        // The pack: its manifest entry is the same document (plus the model's name, blobs under models/0/) and its
        // entries the same blobs.
        exportActorPack(p, "ann", in(dir, "ann.zip"));
        {
            ZipReadLimits limits;
            limits.maxEntryBytes = [](const std::string&) { return std::int64_t(1) << 30; };
            const ZipReader zip(in(dir, "ann.zip"), limits);
            const auto text = zip.read("manifest.json", "the manifest");
            nlohmann::json packed = nlohmann::json::parse(text.begin(), text.end())["models"][0];
            QCOMPARE(packed["name"].get<std::string>(), std::string("default"));
            packed.erase("name");
            EncodedModel fromPack = encodeActorModel(m, "models/0/");
            QCOMPARE(packed.dump(), fromPack.document.dump());
            for (const NamedBlob& b : fromPack.blobs)
                QVERIFY2(zip.read(b.name, b.name) == b.bytes, qPrintable(QString::fromStdString(b.name)));
        }
        Project other = Project::create(in(dir, "b.coart"));
        importActorPack(other, in(dir, "ann.zip"));
        why = same(original, encodeActorModel(other.models().load(other.models().list().at(0).id)), "");
        QVERIFY2(why.isEmpty(), qPrintable("through the pack: " + why));
    }

    // The mouth's calibration (issue 28) is an optional field of the model's document: a model without it (the
    // markers aligner, every model trained before it existed) has none and reads back without, a calibrated one
    // comes back value for value, and a damaged one is refused with the model and what is wrong.
    void mouthCalibrationOfOlderModels()
    {
        ActorModel m = testing::toyActorModel("ann", 12, 5);
        const EncodedModel plain = encodeActorModel(m);
        QVERIFY(!plain.document.contains("mouth_opening"));
        const BlobSource blobs{[&](const std::string& name, const std::string&) {
                                   for (const NamedBlob& b : plain.blobs)
                                       if (b.name == name)
                                           return b.bytes;
                                   return std::vector<std::uint8_t>();
                               },
                               [](const std::string& name, const std::string&) { return "blob " + name; }};
        QVERIFY(!decodeActorModel(plain.document, blobs, "ann", "m").mouthCalibration.calibrated());
        nlohmann::json calibrated = plain.document;
        calibrated["mouth_opening"] = {{"rest", 0.04}, {"noise", 0.006},
                                       {"muscles", {{{"muscle", "lips-apart-left"}, {"full", 0.3}},
                                                    {{"muscle", "jaw-drop"}, {"full", 0.35}}}},
                                       {"explained", {{{"muscle", "levator-labii-superioris"}, {"full", 0.2}}}}};
        const MouthCalibration back = decodeActorModel(calibrated, blobs, "ann", "m").mouthCalibration;
        QCOMPARE(back.rest, 0.04);
        QCOMPARE(back.noise, 0.006);
        QCOMPARE(back.muscles.size(), std::size_t(2));
        QCOMPARE(back.muscles[0].muscle, m.faceTemplate.muscleIndex("lips-apart-left"));
        QCOMPARE(back.muscles[1].full, 0.35);
        QCOMPARE(back.explained.size(), std::size_t(1));
        QCOMPARE(back.explained[0].muscle, m.faceTemplate.muscleIndex("levator-labii-superioris"));
        nlohmann::json jawExplains = calibrated; // a muscle that opens the mouth explains nothing: it is measured
        jawExplains["mouth_opening"]["explained"][0]["muscle"] = "jaw-drop";
        QVERIFY2(expectError([&] { decodeActorModel(jawExplains, blobs, "ann", "m"); }, {"cannot explain"}).isEmpty(), "");
        const auto damaged = [&](const char* key, nlohmann::json value, std::initializer_list<std::string> parts) {
            nlohmann::json d = calibrated;
            if (std::string(key) == "muscle")
                d["mouth_opening"]["muscles"][0]["muscle"] = value;
            else if (std::string(key) == "full")
                d["mouth_opening"]["muscles"][1]["full"] = value;
            else
                d["mouth_opening"][key] = value;
            return expectError([&] { decodeActorModel(d, blobs, "ann", "model \"m\""); }, parts);
        };
        QVERIFY2(damaged("muscle", "smile", {"model \"m\", mouth opening", "\"smile\""}).isEmpty(), "");
        QVERIFY2(damaged("muscle", "mentalis", {"mouth opening", "not a muscle of the template that opens the mouth"}).isEmpty(), "");
        QVERIFY2(damaged("full", 0.05, {"mouth opening", "not above the rest"}).isEmpty(), "");
        QVERIFY2(damaged("noise", -1, {"mouth opening", "noise"}).isEmpty(), "");
        QVERIFY2(damaged("rest", "wide", {"mouth opening", "\"rest\" has the wrong type"}).isEmpty(), "");
        QVERIFY2(damaged("muscles", nlohmann::json::array(), {"mouth opening", "non-empty array"}).isEmpty(), "");
        // The encoder refuses a calibration whose muscle is not in the model's template (one built by hand).
        m.mouthCalibration = {0.04, 0.006, {{99, 0.3}}, {}};
        QVERIFY2(expectError([&] { encodeActorModel(m); }, {"mouth opening", "99"}).isEmpty(), "");
    }

    // One codec per character (core/render/CharacterCodec.h): the store's document and images and the character
    // pack's manifest and entries are the same bytes, and the character comes back identical through either (the
    // pack drops the clip id, which means nothing in another project).
    void characterCodecIsShared()
    {
        QTemporaryDir dir;
        Project p = Project::create(in(dir, "a.coart"));
        Character fox = testing::toyCharacter("fox", 3);
        fox.featherPixels = 4;
        fox.regions[2].samples[0].provenance = {SampleProvenance::Kind::Generated, "", 0, 0};
        const FaceTemplate t = p.faceTemplate();
        const EncodedCharacter original = encodeCharacter(fox, t);
        const long long id = p.characters().save(fox);
        {
            Statement s(p.connection(), "SELECT document FROM characters WHERE id = ?1");
            s.bind(1, id).step();
            QCOMPARE(nlohmann::json::parse(s.getText(0)).dump(), original.document.dump());
            Statement b(p.connection(), "SELECT data FROM character_blobs WHERE character_id = ?1 AND name = ?2");
            for (const NamedBlob& o : original.blobs) {
                b.reset();
                QVERIFY2(b.bind(1, id).bind(2, o.name).step() && b.getBlob(0) == o.bytes, qPrintable(QString::fromStdString(o.name)));
            }
            QCOMPARE(p.connection().scalar("SELECT count(*) FROM character_blobs WHERE character_id = " + std::to_string(id)),
                     static_cast<long long>(original.blobs.size()));
        }
        const auto sameAs = [&](const Character& back) {
            const EncodedCharacter e = encodeCharacter(back, t);
            if (e.document.dump() != original.document.dump())
                return QString::fromStdString("documents differ:\n" + e.document.dump().substr(0, 300));
            for (std::size_t i = 0; i < e.blobs.size(); ++i)
                if (e.blobs[i].name != original.blobs[i].name || e.blobs[i].bytes != original.blobs[i].bytes)
                    return QString::fromStdString("image " + e.blobs[i].name + " differs");
            return QString();
        };
        QString why = sameAs(p.characters().load(id));
        QVERIFY2(why.isEmpty(), qPrintable("store: " + why));
        exportCharacterPack(p, "fox", in(dir, "fox.zip"));
        {
            ZipReadLimits limits;
            limits.maxEntryBytes = [](const std::string&) { return std::int64_t(1) << 30; };
            const ZipReader zip(in(dir, "fox.zip"), limits);
            const auto text = zip.read("manifest.json", "the manifest");
            nlohmann::json manifest = nlohmann::json::parse(text.begin(), text.end());
            for (const char* k : {"format", "version", "template"})
                manifest.erase(k);
            QCOMPARE(manifest.dump(), original.document.dump());
            for (const NamedBlob& b : original.blobs)
                QVERIFY2(zip.read(b.name, b.name) == b.bytes, qPrintable(QString::fromStdString(b.name)));
        }
        Project other = Project::create(in(dir, "b.coart"));
        const StoredCharacter stored = importCharacterPack(other, in(dir, "fox.zip"));
        why = sameAs(other.characters().load(stored.id));
        QVERIFY2(why.isEmpty(), qPrintable("through the pack: " + why));
    }

    void untrainedRegionsRoundTrip()
    {
        // A session that recorded only some gestures leaves regions untrained: no basis, no entries (k = 0).
        QTemporaryDir dir;
        Project p = Project::create(in(dir, "a.coart"));
        const long long ann = p.actors().add("ann");
        ActorModel m = testing::toyActorModel("ann", 16, 3);
        RegionModel& nose = m.regions[5];
        const Eigen::Index d = nose.dimension();
        nose.entries.clear();
        nose.B.resize(d, 0);
        nose.M.resize(0, d);
        nose.gram.resize(0, 0);
        nose.gate = {};
        const ActorModel back = p.models().load(p.models().save(ann, "partial", m));
        QVERIFY(!back.regions[5].trained());
        QCOMPARE(back.regions[5].components(), 0);
        QVERIFY(sameMatrix(back.regions[5].neutralMean, nose.neutralMean));
        QVERIFY(back.regions[4].trained() && sameMatrix(back.regions[4].B, m.regions[4].B));
        // … and through an actor pack into another project.
        exportActorPack(p, "ann", in(dir, "ann.zip"));
        Project other = Project::create(in(dir, "b.coart"));
        QCOMPARE(importActorPack(other, in(dir, "ann.zip")), std::string("ann"));
        const auto models = other.models().list();
        QCOMPARE(models.size(), std::size_t(1));
        const ActorModel packed = other.models().load(models[0].id);
        QVERIFY(!packed.regions[5].trained());
        QVERIFY(sameMatrix(packed.regions[5].neutralMean, nose.neutralMean));
        QVERIFY(packed.regions[4].trained());
    }

    void damagedModelBlobsAreRefused()
    {
        QTemporaryDir dir;
        Project p = Project::create(in(dir, "a.coart"));
        const long long id = p.models().save(p.actors().add("ann"), "default", testing::toyActorModel("ann"));
        Connection& c = p.connection();
        const std::string b = "regions/3/B.camx"; // region 3: eye-left
        const auto original = [&] {
            Statement s(c, "SELECT data FROM model_blobs WHERE model_id = ?1 AND name = ?2");
            s.bind(1, id).bind(2, b).step();
            return s.getBlob(0);
        }();
        const auto store = [&](const std::vector<std::uint8_t>& blob) {
            Statement(c, "UPDATE model_blobs SET data = ?1 WHERE model_id = ?2 AND name = ?3").bindBlob(1, blob).bind(2, id).bind(3, b).run();
        };
        auto flipped = original;
        flipped[flipped.size() / 2] ^= 0x40;
        store(flipped);
        QString why = expectError([&] { p.models().load(id); }, {"a.coart", "eye-left", "basis B", "checksum"});
        QVERIFY2(why.isEmpty(), qPrintable(why));
        store(encodeMatrix(Eigen::MatrixXd::Ones(7, 3))); // well-formed, wrong shape
        why = expectError([&] { p.models().load(id); }, {"basis B", "7 x 3", "expected"});
        QVERIFY2(why.isEmpty(), qPrintable(why));
        store(std::vector<std::uint8_t>(original.begin(), original.begin() + 100)); // truncated
        why = expectError([&] { p.models().load(id); }, {"basis B", "should be"});
        QVERIFY2(why.isEmpty(), qPrintable(why));
        store(original);
        Statement(c, "DELETE FROM model_blobs WHERE model_id = ?1 AND name = ?2").bind(1, id).bind(2, b).run();
        why = expectError([&] { p.models().load(id); }, {"a.coart", "eye-left", "basis B", "missing"});
        QVERIFY2(why.isEmpty(), qPrintable(why));
        Statement(c, "UPDATE models SET document = json_set(document, '$.regions[3].dimension', 1000000000) WHERE id = ?1")
            .bind(1, id)
            .run();
        why = expectError([&] { p.models().load(id); }, {"eye-left", "implausible size"});
        QVERIFY2(why.isEmpty(), qPrintable(why));
        Statement(c, "UPDATE models SET document = '{not json' WHERE id = ?1").bind(1, id).run();
        why = expectError([&] { p.models().load(id); }, {"a.coart", "JSON"});
        QVERIFY2(why.isEmpty(), qPrintable(why));
    }

    void matrixBlobCodec()
    {
        Eigen::MatrixXd m(3, 2);
        m << 1, -2, 3.5, 1e-300, 7, 8;
        const auto blob = encodeMatrix(m);
        QCOMPARE(blob.size(), std::size_t(20 + 6 * 8));
        QVERIFY(sameMatrix(decodeMatrix(blob, "m"), m));
        QCOMPARE(matrixBlobShape(blob, "m").rows, 3LL);
        auto bad = blob;
        bad[0] = 'X';
        QVERIFY2(expectError([&] { decodeMatrix(bad, "m"); }, {"m:", "bad magic"}).isEmpty(), "");
        bad = blob;
        bad[4] = 9; // version 9
        QVERIFY2(expectError([&] { decodeMatrix(bad, "m"); }, {"version 9"}).isEmpty(), "");
        bad = blob;
        bad[8] = bad[9] = bad[10] = bad[11] = 0xff; // 4 billion rows: refused from the header, nothing allocated
        QVERIFY2(expectError([&] { decodeMatrix(bad, "m"); }, {"too large"}).isEmpty(), "");
        QVERIFY2(expectError([&] { decodeMatrix({1, 2, 3}, "m"); }, {"shorter than its header"}).isEmpty(), "");
        QVERIFY2(expectError([&] { decodeVector(blob, "v"); }, {"expected"}).isEmpty(), "");
        QCOMPARE(crc32("123456789", 9), 0xCBF43926u); // the standard CRC-32 check value
    }

    void characterRoundTrip()
    {
        QTemporaryDir dir;
        Project p = Project::create(in(dir, "a.coart"));
        Character fox = testing::toyCharacter("fox");
        const long long session = p.actors().addSession(p.actors().add("ann"), "s");
        testing::writeToyVideo(in(dir, "c.mkv"), 6);
        const long long clip = p.clips().import(session, "smile", "smile", in(dir, "c.mkv"), probeVideo(in(dir, "c.mkv")));
        fox.regions[6].samples[1].provenance = {SampleProvenance::Kind::Clip, "", clip, 4};
        const long long id = p.characters().save(fox);
        const Character back = p.characters().load(id);
        QCOMPARE(back.regions.size(), fox.regions.size());
        QCOMPARE(cv::norm(back.neutral, fox.neutral, cv::NORM_INF), 0.0);
        for (std::size_t r = 0; r < fox.regions.size(); ++r) {
            QCOMPARE(back.regions[r].placement, fox.regions[r].placement);
            QCOMPARE(cv::norm(back.regions[r].mask, fox.regions[r].mask, cv::NORM_INF), 0.0);
            QCOMPARE(back.regions[r].states, fox.regions[r].states);
            QCOMPARE(back.regions[r].samples.size(), fox.regions[r].samples.size());
            for (std::size_t s = 0; s < fox.regions[r].samples.size(); ++s)
                QCOMPARE(cv::norm(back.regions[r].samples[s].image, fox.regions[r].samples[s].image, cv::NORM_INF), 0.0);
        }
        QCOMPARE(back.regions[6].samples[1].provenance.clip, clip);
        QCOMPARE(back.regions[6].samples[1].provenance.frame, 4);
        QCOMPARE(back.regions[0].samples[0].provenance.file, fox.regions[0].samples[0].provenance.file);
        QCOMPARE(p.characters().find("fox")->samples, 38); // 19 muscles, 2 states each
        // Deleting the clip keeps the sample and drops the reference.
        p.clips().remove(clip);
        QCOMPARE(p.characters().load(id).regions[6].samples[1].provenance.clip, 0LL);
        // A sample image of the wrong size is refused on save and, if forced into the file, before decoding.
        Character bad = fox;
        bad.regions[0].samples[0].image = cv::Mat(5, 5, CV_8UC4, cv::Scalar::all(0));
        QVERIFY2(expectError([&] { p.characters().save(bad); }, {"fox", "placement's size"}).isEmpty(), "");
        Statement(p.connection(), "UPDATE characters SET document = json_set(document, '$.regions[0].placement[2]', 41)").run();
        QString why = expectError([&] { p.characters().load(id); }, {"a.coart", "fox", "mask", "the PNG is 40x30, expected 41x30"});
        QVERIFY2(why.isEmpty(), qPrintable(why));
        Statement(p.connection(), "UPDATE characters SET document = json_set(document, '$.regions[0].placement[2]', 40)").run();
        QCOMPARE(p.characters().load(id).regions[0].placement.width, 40);
        Statement(p.connection(), "UPDATE character_blobs SET data = ?1 WHERE name = 'neutral.png'")
            .bindBlob(1, std::vector<std::uint8_t>(50, 7))
            .run();
        why = expectError([&] { p.characters().load(id); }, {"a.coart", "fox", "neutral face", "not a PNG"});
        QVERIFY2(why.isEmpty(), qPrintable(why));
        Statement(p.connection(), "DELETE FROM character_blobs WHERE name = 'neutral.png'").run();
        why = expectError([&] { p.characters().load(id); }, {"a.coart", "fox", "neutral face", "missing"});
        QVERIFY2(why.isEmpty(), qPrintable(why));
    }

    void takesSavedAndAppended()
    {
        QTemporaryDir dir;
        Project p = Project::create(in(dir, "a.coart"));
        Take take{"take-1", 0, 0, 16, 30, {}};
        for (int f = 0; f < 90; ++f)
            take.frames.push_back({f / 30.0, std::vector<double>(16, f / 90.0)});
        const long long id = p.takes().save(take);
        p.takes().append(id, {{3.0, std::vector<double>(16, 1.0)}});
        const Take back = p.takes().load(id);
        QCOMPARE(back.frames.size(), std::size_t(91));
        QCOMPARE(back.frames[45].levels, take.frames[45].levels);
        QCOMPARE(back.frames[90].time, 3.0);
        QCOMPARE(p.takes().get(id).duration, 3.0);
        QVERIFY2(expectError([&] { p.takes().append(id, {{1.0, std::vector<double>(16, 0.0)}}); }, {"back in time"}).isEmpty(), "");
        QVERIFY2(expectError([&] { p.takes().append(id, {{4.0, std::vector<double>(3, 0.0)}}); }, {"3 levels for 16"}).isEmpty(), "");
        QCOMPARE(p.takes().load(id).frames.size(), std::size_t(91)); // the refused appends changed nothing
        // A frame recorded from analysis keeps its found flag and region states (schema version 2).
        TakeFrame analysed{3.5, std::vector<double>(16, 0.25), false, {}};
        for (int r = 0; r < 9; ++r)
            analysed.regions.push_back({r % 3 - 1, r, 0.1 * r, 0.5 + 0.01 * r, 0.9, 1.5 * r});
        p.takes().append(id, {analysed});
        const TakeFrame got = p.takes().load(id).frames.back();
        QVERIFY(!got.found && back.frames[45].found && back.frames[45].regions.empty());
        QCOMPARE(got.regions.size(), std::size_t(9));
        for (int r = 0; r < 9; ++r) {
            const RegionState &a = analysed.regions[std::size_t(r)], &b = got.regions[std::size_t(r)];
            QVERIFY(a.entry == b.entry && a.state == b.state && a.level == b.level && a.score == b.score &&
                    a.confidence == b.confidence && a.energy == b.energy);
        }
        take.frames.resize(10);
        QCOMPARE(p.takes().save(take), id);
        QCOMPARE(p.takes().get(id).frames, 10LL);
        p.takes().remove(id);
        QVERIFY(p.takes().list().empty());
    }

    void saveACopy()
    {
        QTemporaryDir dir;
        const fs::path file = in(dir, "a.coart"), copy = in(dir, "copy.coart");
        makeFilledProject(file, in(dir, "v.mkv"));
        Project p = Project::open(file);
        p.actors().add("after-open"); // in the WAL, not yet checkpointed: the copy must include it
        p.saveCopy(copy);
        QVERIFY2(expectError([&] { p.saveCopy(copy); }, {"already exists"}).isEmpty(), "");
        Project c = Project::open(copy);
        QCOMPARE(c.integrityCheck(), std::string("ok"));
        QVERIFY(c.actors().find("after-open"));
        QCOMPARE(c.info().clips, 1LL);
        QVERIFY(c.clips().media(c.clips().listAll()[0].id) == p.clips().media(p.clips().listAll()[0].id));
        QCOMPARE(c.models().load(c.models().list()[0].id).regions.size(), std::size_t(9));
    }

    void migratesFromEveryEarlierVersion()
    {
        // Version 0 is a CoArt file with no schema yet; each later version is reached by replaying migrations.
        for (int from = 0; from < currentSchemaVersion(); ++from) {
            QTemporaryDir dir;
            const fs::path file = in(dir, "old.coart");
            {
                Connection c(file, Connection::Mode::ReadWriteCreate);
                Transaction t(c);
                c.exec("PRAGMA application_id = " + std::to_string(kApplicationId));
                migrate(c, 0, from);
                t.commit();
            }
            // A read-only look reads it as the current schema without writing the file (a migrated copy in memory).
            const std::string before = fileBytes(file);
            {
                const Project r = Project::open(file, Project::Access::ReadOnly);
                QCOMPARE(r.schemaVersion(), from);
                QCOMPARE(r.info().actors, 0LL);
                QVERIFY(r.models().list().empty());
            }
            QVERIFY(fileBytes(file) == before);
            Project p = Project::open(file);
            QCOMPARE(p.schemaVersion(), currentSchemaVersion());
            QCOMPARE(p.integrityCheck(), std::string("ok"));
            p.actors().add("ann");
            QCOMPARE(p.info().actors, 1LL);
        }
    }

    void version1EditedInPlaceMigratesToVersion2()
    {
        // Version 1 exists in two shapes: as first released, and with the two columns of version 2 already added
        // in place (files made before the schema was frozen). Both must migrate through version 2 and keep a model's
        // signature norms and proposed template.
        for (const bool inPlace : {false, true}) {
            QTemporaryDir dir;
            const fs::path file = in(dir, "v1.coart");
            {
                Connection c(file, Connection::Mode::ReadWriteCreate);
                Transaction t(c);
                c.exec("PRAGMA application_id = " + std::to_string(kApplicationId));
                migrate(c, 0, 1);
                if (inPlace) {
                    c.exec("ALTER TABLE models ADD COLUMN proposed_template_json TEXT");
                    c.exec("ALTER TABLE model_entries ADD COLUMN norms BLOB");
                }
                t.commit();
            }
            Project p = Project::open(file);
            QCOMPARE(p.schemaVersion(), currentSchemaVersion()); // through version 2, and on to the latest
            QCOMPARE(p.integrityCheck(), std::string("ok"));
            ActorModel m = testing::toyActorModel("ann");
            m.proposedTemplate = m.faceTemplate;
            const long long id = p.models().save(p.actors().add("ann"), "default", m);
            const ActorModel back = p.models().load(id);
            QVERIFY(back.regions[0].entries[0].norms.size() > 0);
            QVERIFY(sameMatrix(back.regions[0].entries[0].norms, m.regions[0].entries[0].norms));
            QCOMPARE(writeTemplateJson(back.proposedTemplate), writeTemplateJson(m.proposedTemplate));
        }
    }

    void newerVersionIsRefused()
    {
        QTemporaryDir dir;
        const fs::path file = in(dir, "future.coart");
        Project::create(file);
        {
            Connection c(file, Connection::Mode::ReadWrite);
            c.exec("PRAGMA user_version = " + std::to_string(currentSchemaVersion() + 1));
        }
        const QString why = expectError([&] { Project::open(file); },
                                        {file.string(), "newer", "version " + std::to_string(currentSchemaVersion() + 1)});
        QVERIFY2(why.isEmpty(), qPrintable(why));
    }

    void randomBytesAreNotAProject()
    {
        QTemporaryDir dir;
        const fs::path file = in(dir, "noise.coart");
        writeBytes(file, randomBytes(65536, 3));
        const QString why = expectError([&] { Project::open(file); }, {file.string(), "not an SQLite database"});
        QVERIFY2(why.isEmpty(), qPrintable(why));
    }

    void emptyFileIsNotAProject()
    {
        QTemporaryDir dir;
        const fs::path file = in(dir, "empty.coart");
        writeBytes(file, {});
        QVERIFY2(expectError([&] { Project::open(file); }, {file.string(), "empty"}).isEmpty(), "");
        QVERIFY2(expectError([&] { Project::open(in(dir, "none.coart")); }, {"none.coart", "no such file"}).isEmpty(), "");
    }

    void plainSqliteIsNotAProject()
    {
        QTemporaryDir dir;
        const fs::path file = in(dir, "other.db");
        {
            Connection c(file, Connection::Mode::ReadWriteCreate);
            c.exec("CREATE TABLE actors (id INTEGER PRIMARY KEY, name TEXT)");
        }
        const QString why = expectError([&] { Project::open(file); }, {file.string(), "not a CoArt project"});
        QVERIFY2(why.isEmpty(), qPrintable(why));
    }

    void truncatedFileIsRefused()
    {
        QTemporaryDir dir;
        const fs::path file = in(dir, "a.coart");
        makeFilledProject(file, in(dir, "v.mkv"));
        QVERIFY(!fs::exists(file.string() + "-wal")); // closing checkpointed everything into the file
        const auto size = fs::file_size(file);
        fs::resize_file(file, size / 2);
        QString why = expectError([&] { Project::open(file); }, {file.string(), "truncated"});
        QVERIFY2(why.isEmpty(), qPrintable(why));
        fs::resize_file(file, 60);
        why = expectError([&] { Project::open(file); }, {file.string(), "truncated"});
        QVERIFY2(why.isEmpty(), qPrintable(why));
    }

    void corruptPagesAreRefused()
    {
        QTemporaryDir dir;
        const fs::path file = in(dir, "a.coart");
        makeFilledProject(file, in(dir, "v.mkv"));
        // Overwrite pages 2..5 (the first tables' b-tree pages) with noise, keeping the header page intact.
        std::fstream f(file, std::ios::binary | std::ios::in | std::ios::out);
        const auto noise = randomBytes(4 * 4096, 9);
        f.seekp(4096);
        f.write(noise.data(), static_cast<std::streamsize>(noise.size()));
        f.close();
        const QString why = expectError([&] { Project::open(file); }, {file.string(), "corrupt"});
        QVERIFY2(why.isEmpty(), qPrintable(why));
    }

    void fullDiskDuringImport()
    {
        QTemporaryDir dir;
        Project p = Project::create(in(dir, "a.coart"));
        const long long session = p.actors().addSession(p.actors().add("ann"), "s");
        testing::writeToyVideo(in(dir, "small.mkv"), 8);
        const long long first = p.clips().import(session, "neutral", "neutral", in(dir, "small.mkv"), probeVideo(in(dir, "small.mkv")));
        const auto before = p.clips().media(first);
        writeBytes(in(dir, "big.mkv"), randomBytes(3 << 20, 5));
        p.setSizeLimit(static_cast<long long>(p.connection().scalar("PRAGMA page_count") *
                                              p.connection().scalar("PRAGMA page_size")) + (1 << 20));
        const QString why = expectError(
            [&] { p.clips().import(session, "smile", "smile", in(dir, "big.mkv"), VideoInfo{90, 30, {64, 48}}); },
            {"a.coart", "disk is full"});
        QVERIFY2(why.isEmpty(), qPrintable(why));
        QCOMPARE(p.clips().list(session).size(), std::size_t(1));
        QVERIFY(p.clips().media(first) == before);
        QCOMPARE(p.integrityCheck(), std::string("ok"));
        p.actors().add("still-works"); // small changes still fit
        Project again = Project::open(in(dir, "a.coart"));
        QCOMPARE(again.info().clips, 1LL);
        QVERIFY(again.actors().find("still-works"));
    }

    void cliNewAndInfo()
    {
        QTemporaryDir dir;
        const QString file = dir.filePath("p.coart");
        Run r = coartCli({"new", file});
        QCOMPARE(r.code, 0);
        QVERIFY(r.out.contains("schema version " + QByteArray::number(currentSchemaVersion())));
        r = coartCli({"new", file});
        QCOMPARE(r.code, 1);
        QVERIFY2(r.err.startsWith("coart new: " + file.toUtf8()) && r.err.count('\n') == 1, r.err.constData());
        {
            Project p = Project::open(file.toStdString());
            const long long ann = p.actors().add("ann");
            p.actors().addSession(ann, "s");
            p.models().save(ann, "m", testing::toyActorModel("ann"));
        }
        r = coartCli({"info", file, "--json"});
        QCOMPARE(r.code, 0);
        const auto j = nlohmann::json::parse(r.out.toStdString());
        QCOMPARE(j["schema_version"].get<int>(), currentSchemaVersion());
        QCOMPARE(j["actors"].get<int>(), 1);
        QCOMPARE(j["sessions"].get<int>(), 1);
        QCOMPARE(j["models"].get<int>(), 1);
        QCOMPARE(j["clips"].get<int>(), 0);
        QCOMPARE(j["characters"].get<int>(), 0);
        QVERIFY(j["sizes"]["model_bytes"].get<long long>() > 0);
        QCOMPARE(j["integrity"].get<std::string>(), std::string("ok"));
        // A template from a file, and a bad one.
        const QString tpl = dir.filePath("t.json");
        FaceTemplate t = defaultTemplate();
        t.name = "mine";
        writeBytes(tpl.toStdString(), [&] { const auto s = writeTemplateJson(t); return std::vector<char>(s.begin(), s.end()); }());
        QCOMPARE(coartCli({"new", dir.filePath("q.coart"), "--template", tpl}).code, 0);
        QVERIFY(coartCli({"info", dir.filePath("q.coart")}).out.contains("template \"mine\""));
        writeBytes(tpl.toStdString(), {'{', '}'});
        r = coartCli({"new", dir.filePath("r.coart"), "--template", tpl});
        QCOMPARE(r.code, 1);
        QVERIFY(!QFile::exists(dir.filePath("r.coart")));
        // Bad files: one line naming the file, non-zero exit.
        const QString noise = dir.filePath("noise.coart");
        writeBytes(noise.toStdString(), randomBytes(5000, 1));
        r = coartCli({"info", noise, "--json"});
        QCOMPARE(r.code, 1);
        QVERIFY2(r.err.startsWith("coart info: " + noise.toUtf8()) && r.err.count('\n') == 1, r.err.constData());
        QVERIFY(r.out.isEmpty());
    }

    // One connection, two threads (the studio's worker importing while the live preview records): another
    // thread's change never runs inside this thread's transaction — it waits for it to end, and is neither folded
    // into it nor rolled back with it.
    void anotherThreadsWriteIsNeverFoldedIntoATransaction()
    {
        QTemporaryDir dir;
        Project p = Project::create(in(dir, "t.coart"));
        std::promise<void> begun;
        std::promise<void> otherStarted;
        std::thread worker([&] {
            Transaction tx(p.connection());
            Statement(p.connection(), "INSERT INTO settings (key, value) VALUES ('worker', 'rolled back')").run();
            begun.set_value();
            otherStarted.get_future().wait();
            // Give the other thread time to try its write while this transaction is open.
            std::this_thread::sleep_for(std::chrono::milliseconds(300));
            // No commit: the worker's change is rolled back.
        });
        begun.get_future().wait();
        std::thread other([&] {
            otherStarted.set_value();
            p.setSetting("other", "kept"); // its own transaction: waits for the worker's to end
        });
        other.join();
        worker.join();
        QCOMPARE(p.setting("other").value_or("lost"), std::string("kept"));
        QVERIFY(!p.setting("worker"));
    }

    // The header is read through SQLite's own handle: opening the project a second time in the process (the
    // studio reopening it, a read-only look) leaves the first connection's POSIX locks in place.
    void openingTheProjectAgainKeepsTheLocks()
    {
        QTemporaryDir dir;
        const fs::path file = in(dir, "l.coart");
        Project p = Project::create(file);
        p.setSetting("a", "1");
        const auto before = lockHolders(file);
        QVERIFY(before && before->self);
        {
            Project again = Project::open(file, Project::Access::ReadOnly);
            QCOMPARE(again.setting("a").value_or(""), std::string("1"));
        }
        const auto after = lockHolders(file);
        QVERIFY2(after && after->self, "a second open in the process cancelled the first connection's locks");
        // And a reopen after they were lost takes them again, with the connection configured as before.
        // Losing the lock on the database file alone is enough to be invisible (another program closing it would
        // take it exclusively and delete the log), though the one on -shm stays.
        {
            std::ifstream behind(file, std::ios::binary);
            char b[4];
            behind.read(b, 4);
        }
        QVERIFY(!lockHolders(file)->self);
        QVERIFY(p.reacquireLocks());
        QVERIFY(lockHolders(file)->self);
        QCOMPARE(p.connection().scalar("PRAGMA foreign_keys"), 1LL);
        QCOMPARE(p.setting("a").value_or(""), std::string("1"));
    }

    // A reopen that cannot open the file again (here its name now names a folder) leaves a closed connection
    // that says so on every use, instead of a null handle the next statement would crash on; what was committed
    // is still in the file.
    void aReopenThatFailsLeavesAConnectionThatSaysSo()
    {
        QTemporaryDir dir;
        const fs::path file = in(dir, "r.coart");
        {
            Project p = Project::create(file);
            p.setSetting("kept", "yes");
            db::Connection& c = p.connection();
            const fs::path moved = in(dir, "moved.coart");
            fs::rename(file, moved);
            fs::create_directory(file);
            QVERIFY_THROWS_EXCEPTION(Error, c.reopen());
            try {
                p.setting("kept");
                QFAIL("a closed connection was used");
            } catch (const Error& e) {
                QVERIFY2(QString(e.what()).contains("could not be opened again"), e.what());
                QVERIFY2(QString(e.what()).contains("r.coart"), e.what());
            }
            QVERIFY_THROWS_EXCEPTION(Error, c.tryLock());
            fs::remove(file);
            fs::rename(moved, file);
        } // closing the closed connection is harmless
        QCOMPARE(Project::open(file, Project::Access::ReadOnly).setting("kept").value_or(""), std::string("yes"));
    }
};

QTEST_GUILESS_MAIN(TestDb)
#include "test_db.moc"
