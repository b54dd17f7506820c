// Characters in projects and character packs, end to end through the `coart` CLI: import the bundled character
// into a project, render its sheet and frames from it (identical to the folder forms), export a pack, import it
// into another project with every image exact — and hostile packs (built here with libzip) refused with a message
// naming the pack and the entry, the project unchanged.
#include "tests/support/CoartProcess.h"
#include "tests/support/ZipEntries.h"
#include "core/Error.h"
#include "core/model/FaceTemplate.h"
#include "core/render/CharacterPack.h"
#include "db/Project.h"

#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>

#include <QProcess>
#include <QTemporaryDir>
#include <QtTest>

#include <filesystem>
#include <fstream>
#include <string>
#include <utility>
#include <vector>

namespace {

namespace fs = std::filesystem;
using Entries = coart::test::ZipEntries;
using coart::test::bytesOf;
using coart::test::readZip;
using coart::test::writeZip;

using Run = coart::test::CliRun;

Run cli(const QStringList& args) { return coart::test::runCoart(args); }

QString pipFolder() { return qEnvironmentVariable("COART_SOURCE_DIR") + "/characters/pip"; }

std::vector<uchar> readFile(const fs::path& f) { return coart::test::readFileBytes(f); }

bool samePixels(const cv::Mat& a, const cv::Mat& b)
{
    return a.size() == b.size() && a.type() == b.type() && cv::norm(a, b, cv::NORM_INF) == 0;
}

coart::Character loadFromProject(const QString& file, const std::string& name)
{
    const auto p = coart::db::Project::open(file.toStdString(), coart::db::Project::Access::ReadOnly);
    return p.characters().load(p.characters().find(name).value().id);
}

// Every field and every image of two characters, exactly.
void compareCharacters(const coart::Character& a, const coart::Character& b)
{
    QCOMPARE(a.name, b.name);
    QCOMPARE(a.featherPixels, b.featherPixels);
    QVERIFY(samePixels(a.neutral, b.neutral));
    QCOMPARE(a.regions.size(), b.regions.size());
    for (std::size_t r = 0; r < a.regions.size(); ++r) {
        const auto& ra = a.regions[r];
        const auto& rb = b.regions[r];
        QCOMPARE(ra.name, rb.name);
        QCOMPARE(ra.placement, rb.placement);
        QVERIFY2(samePixels(ra.mask, rb.mask), ra.name.c_str());
        QCOMPARE(ra.muscles, rb.muscles);
        QCOMPARE(ra.states, rb.states);
        QCOMPARE(ra.samples.size(), rb.samples.size());
        for (const auto& s : ra.samples) {
            const coart::StateSample* t = rb.sample(s.muscle, s.state);
            QVERIFY(t);
            QVERIFY2(samePixels(s.image, t->image), (ra.name + " " + std::to_string(s.state)).c_str());
            QCOMPARE(int(s.provenance.kind), int(t->provenance.kind));
            QCOMPARE(s.provenance.file, t->provenance.file);
        }
    }
    // The mouth shapes (issue 25), pixel for pixel.
    QCOMPARE(a.mouth.area, b.mouth.area);
    QCOMPARE(a.mouth.letters(), b.mouth.letters());
    if (!a.mouth.area.empty())
        QVERIFY(samePixels(a.mouth.mask, b.mouth.mask));
    for (std::size_t i = 0; i < a.mouth.drawings.size(); ++i) {
        QVERIFY(samePixels(a.mouth.drawings[i].image, b.mouth.drawings[i].image));
        QCOMPARE(a.mouth.drawings[i].provenance.file, b.mouth.drawings[i].provenance.file);
    }
}

} // namespace

class TestPack : public QObject {
    Q_OBJECT
    QTemporaryDir dir_;
    QString projectA_, pack_;

    QString path(const QString& name) const { return dir_.filePath(name); }

private slots:
    void initTestCase()
    {
        QVERIFY(dir_.isValid());
        projectA_ = path("a.coart");
        pack_ = path("pip.zip");
        QCOMPARE(cli({"new", projectA_}).code, 0);
        const Run r = cli({"character", "import", projectA_, pipFolder()});
        QVERIFY2(r.code == 0, r.err.constData());
        QVERIFY(r.out.contains("imported character \"pip\""));
        const Run e = cli({"export", projectA_, "--character", "pip", "--out", pack_});
        QVERIFY2(e.code == 0, e.err.constData());
    }

    void reimportReplaces()
    {
        const Run r = cli({"character", "import", projectA_, pipFolder()});
        QVERIFY2(r.code == 0, r.err.constData());
        QVERIFY(r.out.contains("replaced character \"pip\""));
        const Run l = cli({"character", "list", projectA_, "--json"});
        QCOMPARE(l.code, 0);
        const auto j = nlohmann::json::parse(l.out.toStdString());
        QCOMPARE(j.size(), std::size_t(1));
        QCOMPARE(j[0]["name"].get<std::string>(), std::string("pip"));
        QCOMPARE(j[0]["regions"].get<int>(), 9);
        // The stored character is the folder's, pixel for pixel (the SVG art rasterised once, kept as PNG).
        const auto p = coart::db::Project::open(projectA_.toStdString(), coart::db::Project::Access::ReadOnly);
        QCOMPARE(p.characters().list().size(), std::size_t(1));
    }

    void sheetFromProjectEqualsFolderSheet()
    {
        const Run a = cli({"character", "sheet", projectA_, "--character", "pip", "--out", path("sheet-p.png")});
        QVERIFY2(a.code == 0, a.err.constData());
        const Run b = cli({"character", "sheet", "--folder", pipFolder(), "--out", path("sheet-f.png")});
        QVERIFY2(b.code == 0, b.err.constData());
        const cv::Mat p = cv::imread(path("sheet-p.png").toStdString(), cv::IMREAD_UNCHANGED);
        QVERIFY(!p.empty());
        QVERIFY(samePixels(p, cv::imread(path("sheet-f.png").toStdString(), cv::IMREAD_UNCHANGED)));
    }

    void renderFromProject()
    {
        // 10 frames: every muscle rising from 0 to 1, so the last frame has every region at its top state.
        const coart::FaceTemplate& t = coart::defaultTemplate();
        std::ofstream csv(path("curves.csv").toStdString());
        csv << "frame,time";
        for (const auto& m : t.muscles)
            csv << "," << m.name;
        csv << "\n";
        for (int f = 0; f < 10; ++f) {
            csv << f << "," << f / 30.0;
            for (std::size_t m = 0; m < t.muscles.size(); ++m)
                csv << "," << f / 9.0;
            csv << "\n";
        }
        csv.close();
        const QStringList common = {"--curves", path("curves.csv"), "--size", "200x240", "--blend", "linear"};
        const Run p = cli(QStringList{"render", projectA_, "--character", "pip", "--out", path("frames-p")} + common);
        QVERIFY2(p.code == 0, p.err.constData());
        QVERIFY2(p.out.contains("10 frames"), p.out.constData());
        const Run f = cli(QStringList{"render", "--folder", pipFolder(), "--out", path("frames-f")} + common);
        QVERIFY2(f.code == 0, f.err.constData());
        std::vector<fs::path> frames;
        for (const auto& e : fs::directory_iterator(path("frames-p").toStdString()))
            frames.push_back(e.path());
        std::sort(frames.begin(), frames.end());
        QCOMPARE(frames.size(), std::size_t(10));
        for (const auto& file : frames) {
            const cv::Mat a = cv::imread(file.string(), cv::IMREAD_UNCHANGED);
            QCOMPARE(a.size(), cv::Size(200, 240));
            const cv::Mat b = cv::imread((fs::path(path("frames-f").toStdString()) / file.filename()).string(),
                                         cv::IMREAD_UNCHANGED);
            QVERIFY2(samePixels(a, b), file.filename().c_str());
        }
        // The curves drive it: the first (neutral) and last (every muscle at 1) frames differ.
        QVERIFY(!samePixels(cv::imread(frames.front().string()), cv::imread(frames.back().string())));
        const Run mp4 = cli(QStringList{"render", projectA_, "--character", "pip", "--out", path("out.mp4")} + common);
        QVERIFY2(mp4.code == 0, mp4.err.constData());
        QVERIFY(fs::file_size(path("out.mp4").toStdString()) > 1000);
    }

    void projectFormErrors()
    {
        const Run none = cli({"character", "sheet", projectA_, "--character", "nobody", "--out", path("x.png")});
        QCOMPARE(none.code, 1);
        QVERIFY2(none.err.contains(projectA_.toUtf8() + ": no character \"nobody\" (the project has pip)"),
                 none.err.constData());
        const Run noName = cli({"render", projectA_, "--curves", path("curves.csv"), "--out", path("y")});
        QCOMPARE(noName.code, 1);
        QVERIFY2(noName.err.contains("--character NAME is required"), noName.err.constData());
        const Run both = cli({"character", "sheet", projectA_, "--folder", pipFolder(), "--out", path("x.png")});
        QVERIFY(both.code != 0);
        const Run badFolder = cli({"character", "import", projectA_, path("no-such-folder")});
        QCOMPARE(badFolder.code, 1);
        QVERIFY2(badFolder.err.contains("no-such-folder"), badFolder.err.constData());
        QCOMPARE(cli({"character", "import", path("missing.coart"), pipFolder()}).code, 1);
    }

    void packRoundTripIsExact()
    {
        const QString projectB = path("b.coart");
        QCOMPARE(cli({"new", projectB}).code, 0);
        const Run r = cli({"import", pack_, projectB});
        QVERIFY2(r.code == 0, r.err.constData());
        QVERIFY(r.out.contains("imported character \"pip\""));
        const coart::Character a = loadFromProject(projectA_, "pip");
        const coart::Character b = loadFromProject(projectB, "pip");
        compareCharacters(a, b);

        // The pack itself, as an engine reads it: the manifest by name, the PNGs decoded by any decoder.
        const Entries entries = readZip(pack_.toStdString());
        std::map<std::string, std::vector<uchar>> byName(entries.begin(), entries.end());
        const auto m = nlohmann::json::parse(byName.at("manifest.json"));
        QCOMPARE(m["format"].get<std::string>(), std::string("coart-character-pack"));
        QCOMPARE(m["regions"].size(), a.regions.size());
        QVERIFY(samePixels(cv::imdecode(byName.at("neutral.png"), cv::IMREAD_UNCHANGED), a.neutral));
        std::size_t images = 1;
        for (std::size_t r = 0; r < a.regions.size(); ++r) {
            const auto& rj = m["regions"][r];
            QCOMPARE(rj["name"].get<std::string>(), a.regions[r].name);
            QVERIFY(samePixels(cv::imdecode(byName.at(rj["mask"]), cv::IMREAD_UNCHANGED), a.regions[r].mask));
            ++images;
            for (const auto& mj : rj["muscles"]) {
                const int muscle = coart::defaultTemplate().muscleIndex(mj["muscle"].get<std::string>());
                QCOMPARE(mj["states"].get<int>(), a.regions[r].statesOf(muscle));
                for (const auto& sj : mj["samples"]) {
                    const auto* s = a.regions[r].sample(muscle, sj["state"].get<int>());
                    QVERIFY(s);
                    QVERIFY(samePixels(cv::imdecode(byName.at(sj["image"]), cv::IMREAD_UNCHANGED), s->image));
                    QCOMPARE(sj["provenance"]["kind"].get<std::string>(), std::string("file"));
                    ++images;
                }
            }
        }
        // pip's nine mouth shapes and the mouth area's mask (docs/character-pack.md).
        QCOMPARE(a.mouth.letters(), std::string("ABCDEFGHX"));
        const auto& mouth = m["mouth"];
        QVERIFY(samePixels(cv::imdecode(byName.at(mouth["mask"]), cv::IMREAD_UNCHANGED), a.mouth.mask));
        ++images;
        QCOMPARE(mouth["shapes"].size(), std::size_t(9));
        for (const auto& sj : mouth["shapes"]) {
            const coart::MouthShape shape = coart::shapeFromLetter(sj["shape"].get<std::string>().at(0));
            QCOMPARE(sj["image"].get<std::string>(), "mouth/" + sj["shape"].get<std::string>() + ".png");
            QVERIFY(samePixels(cv::imdecode(byName.at(sj["image"]), cv::IMREAD_UNCHANGED),
                               a.mouth.drawings[static_cast<std::size_t>(shape)].image));
            ++images;
        }
        QCOMPARE(entries.size(), images + 1); // + the manifest: nothing else in the pack

        // Export → import → export gives the same images again.
        const QString pack2 = path("pip2.zip");
        QCOMPARE(cli({"export", projectB, "--character", "pip", "--out", pack2}).code, 0);
        const Entries again = readZip(pack2.toStdString());
        QCOMPARE(again.size(), entries.size());
        for (const auto& [name, bytes] : again)
            if (name != "manifest.json")
                QVERIFY2(byName.at(name) == bytes, name.c_str());
    }

    void hostilePacksAreRefused()
    {
        const QString victim = path("victim.coart");
        QCOMPARE(cli({"new", victim}).code, 0);
        QCOMPARE(cli({"import", pack_, victim}).code, 0);
        const QByteArray before = cli({"character", "list", victim, "--json"}).out;
        const Entries good = readZip(pack_.toStdString());
        auto with = [&](auto change) {
            Entries e = good;
            change(e);
            return e;
        };
        auto entry = [](Entries& e, const std::string& name) -> std::vector<uchar>& { return coart::test::zipEntry(e, name); };
        auto drop = [](Entries& e, const std::string& name) {
            e.erase(std::remove_if(e.begin(), e.end(), [&](const auto& x) { return x.first == name; }), e.end());
        };
        const std::string state = "states/nose/levator-labii-superioris-2.png";

        struct Case {
            const char* name;
            Entries entries;
            std::vector<std::string> expected; // substrings of the one-line error
        };
        std::vector<Case> cases;
        cases.push_back({"traversal", with([](Entries& e) { e.emplace_back("masks/../../evil.png", bytesOf("x")); }),
                         {"\"masks/../../evil.png\"", "path traversal"}});
        cases.push_back({"absolute", with([](Entries& e) { e.emplace_back("/tmp/evil.png", bytesOf("x")); }),
                         {"\"/tmp/evil.png\"", "absolute path"}});
        cases.push_back({"backslash", with([](Entries& e) { e.emplace_back("..\\evil.png", bytesOf("x")); }),
                         {"\"..\\evil.png\"", "backslash"}});
        cases.push_back({"manifest bomb", with([&](Entries& e) {
                             entry(e, "manifest.json").resize(std::size_t(5) << 20, ' '); // still valid JSON
                         }),
                         {"\"manifest.json\"", "more than the 4194304 allowed"}});
        cases.push_back({"too many entries", with([](Entries& e) {
                             for (int i = 0; i < 4100; ++i)
                                 e.emplace_back("extra/" + std::to_string(i), bytesOf("x"));
                         }),
                         {"entries, more than a character pack may have (4096)"}});
        cases.push_back({"no manifest", with([&](Entries& e) { drop(e, "manifest.json"); }), {"no manifest.json"}});
        cases.push_back({"corrupt manifest", with([&](Entries& e) { entry(e, "manifest.json") = bytesOf("{\"format\": "); }),
                         {"manifest.json: not valid JSON"}});
        cases.push_back({"wrong format", with([&](Entries& e) { entry(e, "manifest.json") = bytesOf("{\"format\": \"zip\"}"); }),
                         {"manifest.json: not a character pack manifest"}});
        cases.push_back({"corrupt PNG", with([&](Entries& e) {
                             auto& b = entry(e, state);
                             for (std::size_t i = 40; i < b.size(); ++i) // keep the signature and IHDR
                                 b[i] = uchar(i * 7);
                         }),
                         {"\"" + state + "\"", "corrupt PNG"}});
        cases.push_back({"not a PNG", with([&](Entries& e) { entry(e, "neutral.png") = bytesOf("GIF89a........"); }),
                         {"\"neutral.png\" (the neutral face): not a PNG"}});
        cases.push_back({"wrong size", with([&](Entries& e) {
                             cv::imencode(".png", cv::Mat(5, 7, CV_8UC4, cv::Scalar::all(9)), entry(e, state));
                         }),
                         {"\"" + state + "\"", "the PNG is 7x5, expected"}});
        cases.push_back({"missing state", with([&](Entries& e) { drop(e, state); }),
                         {"entry \"" + state + "\" is not in the pack"}});

        for (const Case& c : cases) {
            const QString bad = path(QString("bad-%1.zip").arg(c.name).replace(' ', '-'));
            writeZip(bad.toStdString(), c.entries);
            const Run r = cli({"import", bad, victim});
            QVERIFY2(r.code == 1, c.name);
            // One line from coart; before it only libpng's own complaint about a corrupt PNG (OpenCV's decoder
            // prints it to stderr).
            const QList<QByteArray> lines = r.err.trimmed().split('\n');
            for (qsizetype i = 0; i + 1 < lines.size(); ++i)
                QVERIFY2(lines[i].startsWith("libpng "), r.err.constData());
            QVERIFY2(lines.last().startsWith("coart import: " + bad.toUtf8() + ": "), r.err.constData());
            for (const auto& e : c.expected)
                QVERIFY2(lines.last().contains(e.c_str()), (std::string(c.name) + ": " + r.err.toStdString()).c_str());
            QCOMPARE(cli({"character", "list", victim, "--json"}).out, before);
        }

        // Duplicate names: libzip refuses to write them, so write a unique name of the same length and patch it.
        {
            Entries e = good;
            e.emplace_back("neutral.pnX", entry(e, "neutral.png"));
            const QString bad = path("bad-duplicate.zip");
            writeZip(bad.toStdString(), e);
            std::vector<uchar> bytes = readFile(bad.toStdString());
            const std::string from = "neutral.pnX";
            int patched = 0;
            for (auto it = bytes.begin(); (it = std::search(it, bytes.end(), from.begin(), from.end())) != bytes.end(); ++patched)
                it[10] = 'g';
            QCOMPARE(patched, 2); // the local header and the central directory
            std::ofstream(bad.toStdString(), std::ios::binary).write(reinterpret_cast<const char*>(bytes.data()),
                                                                   static_cast<std::streamsize>(bytes.size()));
            const Run r = cli({"import", bad, victim});
            QCOMPARE(r.code, 1);
            QVERIFY2(r.err.contains(bad.toUtf8() + ": entry \"neutral.png\" appears more than once"), r.err.constData());
            QCOMPARE(cli({"character", "list", victim, "--json"}).out, before);
        }

        // A flipped byte inside a stored PNG: libzip's CRC check catches it while inflating.
        {
            std::vector<uchar> bytes = readFile(pack_.toStdString());
            std::vector<uchar> png;
            for (const auto& [name, b] : good)
                if (name == "neutral.png")
                    png = b;
            QVERIFY(png.size() > 200);
            const auto middle = png.begin() + static_cast<std::ptrdiff_t>(png.size() / 2);
            const auto at = std::search(bytes.begin(), bytes.end(), middle, middle + 64);
            QVERIFY(at != bytes.end()); // PNGs are stored, not deflated, in a pack
            *at ^= 0x40;
            const QString bad = path("bad-crc.zip");
            std::ofstream(bad.toStdString(), std::ios::binary).write(reinterpret_cast<const char*>(bytes.data()),
                                                                   static_cast<std::streamsize>(bytes.size()));
            const Run r = cli({"import", bad, victim});
            QCOMPARE(r.code, 1);
            QVERIFY2(r.err.contains(bad.toUtf8() + ": entry \"neutral.png\": corrupt data"), r.err.constData());
        }

        // Not a zip at all, and no file.
        {
            const QString bad = path("bad-not-zip.zip");
            std::ofstream(bad.toStdString()) << "hello";
            const Run r = cli({"import", bad, victim});
            QCOMPARE(r.code, 1);
            QVERIFY2(r.err.contains(bad.toUtf8() + ": not a readable zip archive"), r.err.constData());
            const Run missing = cli({"import", path("nothing.zip"), victim});
            QVERIFY2(missing.err.contains("nothing.zip: no such pack file"), missing.err.constData());
        }
        QCOMPARE(cli({"character", "list", victim, "--json"}).out, before);
    }

    // Provenance travels with the samples; a clip id is the exporting project's, so only its frame is kept.
    void provenanceRoundTrip()
    {
        coart::Character c = loadFromProject(projectA_, "pip");
        auto& samples = c.regions.front().samples;
        QVERIFY(samples.size() >= 3);
        samples[0].provenance = {coart::SampleProvenance::Kind::Clip, "", 7, 12};
        samples[1].provenance = {coart::SampleProvenance::Kind::Generated, "", 0, 0};
        const std::string file = path("provenance.zip").toStdString();
        coart::writeCharacterPack(c, coart::defaultTemplate(), file);
        const coart::Character back = coart::readCharacterPack(file, coart::defaultTemplate());
        const auto& b = back.regions.front();
        const auto* clip = b.sample(samples[0].muscle, samples[0].state);
        QCOMPARE(int(clip->provenance.kind), int(coart::SampleProvenance::Kind::Clip));
        QCOMPARE(clip->provenance.clip, 0LL);
        QCOMPARE(clip->provenance.frame, 12);
        QCOMPARE(int(b.sample(samples[1].muscle, samples[1].state)->provenance.kind),
                 int(coart::SampleProvenance::Kind::Generated));
        QCOMPARE(b.sample(samples[2].muscle, samples[2].state)->provenance.file, samples[2].provenance.file);
        QVERIFY(!samples[2].provenance.file.empty());
    }

    // The per-image cap (checked here with a small cap on a real pack, which the default caps read).
    void imageCapIsApplied()
    {
        coart::PackLimits small;
        small.maxImageBytes = 64;
        try {
            coart::readCharacterPack(pack_.toStdString(), coart::defaultTemplate(), small);
            QFAIL("a pack over the image cap was read");
        } catch (const coart::Error& e) {
            QVERIFY2(std::string(e.what()).find("more than the 64 allowed") != std::string::npos, e.what());
        }
        // And the defaults read it.
        QCOMPARE(coart::readCharacterPack(pack_.toStdString(), coart::defaultTemplate()).name, std::string("pip"));
    }
};

QTEST_GUILESS_MAIN(TestPack)
#include "test_pack.moc"
