// core/render: feathered masks, compositing arithmetic and order, state mapping, cross-fades, character folders
// (bundled ones and broken ones), video-extracted characters, curves, frame writing and the CLI commands.
#include "core/Error.h"
#include "core/model/FaceTemplate.h"
#include "core/model/RegionMask.h"
#include "core/render/AlphaResize.h"
#include "core/render/CharacterEditing.h"
#include "core/render/CharacterFolder.h"
#include "core/render/CharacterPack.h"
#include "core/render/CharacterSheet.h"
#include "core/render/Compositor.h"
#include "core/render/CurvesCsv.h"
#include "core/render/FeatherMask.h"
#include "core/render/FrameWriter.h"
#include "core/render/MouthShapes.h"
#include "core/render/RenderCurves.h"
#include "core/render/StateCrossFade.h"
#include "core/render/StateMapping.h"
#include "core/render/VideoCharacter.h"
#include "core/svg/SvgRasterizer.h"
#include "tests/support/CoartProcess.h"
#include "tests/support/ZipEntries.h"

#include <QDir>
#include <QProcess>
#include <QTemporaryDir>
#include <QtTest>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>

#include <filesystem>
#include <fstream>

using namespace coart;
namespace fs = std::filesystem;

namespace {

// The default template's muscle count: every level vector of these tests has one level per muscle.
std::size_t muscleCount() { return defaultTemplate().muscles.size(); }

// A flat character: `canvas` of one colour, regions given by placement; masks fill the placement.
Character flatCharacter(cv::Size canvas, cv::Scalar colour, int feather)
{
    Character c;
    c.name = "flat";
    c.neutral = cv::Mat(canvas, CV_8UC4, colour);
    c.featherPixels = feather;
    return c;
}

CharacterRegion flatRegion(const std::string& name, cv::Rect placement, int muscle,
                           const std::vector<cv::Scalar>& stateColours)
{
    CharacterRegion r;
    r.name = name;
    r.placement = placement;
    r.mask = cv::Mat1b(placement.size(), 255);
    r.muscles = {muscle};
    r.states = {static_cast<int>(stateColours.size())};
    for (std::size_t k = 0; k < stateColours.size(); ++k)
        r.samples.push_back({muscle, static_cast<int>(k) + 1, cv::Mat(placement.size(), CV_8UC4, stateColours[k]), {}});
    return r;
}

std::string errorOf(const std::function<void()>& f)
{
    try {
        f();
    } catch (const Error& e) {
        return e.what();
    }
    return "(no error)";
}

// A flat character with two mouth regions (mouth-left, mouth-right: green states), a chin on top of them (blue) and
// mouth shapes A-F (and G when `withG`) over the mouth regions' union, each drawing one colour: shape k is (10k, 0,
// 200, 255). The mouth regions' muscles are the default template's zygomaticus left/right (9, 10), the chin's
// mentalis (15).
Character talkingCharacter(bool withG)
{
    Character c = flatCharacter({60, 40}, {100, 100, 100, 255}, 2);
    c.regions.push_back(flatRegion("mouth-left", {4, 10, 26, 20}, 9, {{0, 255, 0, 255}}));
    c.regions.push_back(flatRegion("mouth-right", {30, 10, 26, 20}, 10, {{0, 200, 0, 255}}));
    c.regions.push_back(flatRegion("chin", {20, 24, 20, 14}, 15, {{255, 0, 0, 255}}));
    c.mouth = defaultMouthArea(c);
    for (const char letter : std::string(withG ? "ABCDEFG" : "ABCDEF"))
        c.mouth.drawings[static_cast<std::size_t>(shapeFromLetter(letter))].image =
            cv::Mat(c.mouth.area.size(), CV_8UC4, cv::Scalar(10.0 * (letter - 'A'), 0, 200, 255));
    return c;
}

cv::Vec4b shapeColour(char letter) { return {static_cast<uchar>(10 * (letter - 'A')), 0, 200, 255}; }

void writeText(const fs::path& file, const std::string& text)
{
    fs::create_directories(file.parent_path());
    std::ofstream(file, std::ios::binary) << text;
}

// A small valid character folder "tiny": 64x64, region "nose" at (16,16) 20x20, two PNG states, one SVG state of
// mentalis in region "chin".
void writeTinyCharacter(const fs::path& dir)
{
    fs::create_directories(dir / "states");
    cv::imwrite((dir / "neutral.png").string(), cv::Mat(64, 64, CV_8UC4, cv::Scalar(90, 120, 150, 255)));
    cv::imwrite((dir / "states/nose-1.png").string(), cv::Mat(20, 20, CV_8UC4, cv::Scalar(0, 0, 255, 255)));
    cv::imwrite((dir / "states/nose-2.png").string(), cv::Mat(20, 20, CV_8UC3, cv::Scalar(0, 255, 0)));
    writeText(dir / "states/chin-1.svg",
              "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"24\" height=\"10\" viewBox=\"0 0 24 10\">"
              "<rect width=\"24\" height=\"10\" fill=\"#ff0000\"/></svg>");
    writeText(dir / "manifest.json", R"({
 "format": "coart-character", "version": 1, "name": "tiny", "canvas": [64, 64], "neutral": "neutral.png",
 "feather": 3,
 "regions": [
  {"name": "nose", "placement": [16, 16, 20, 20], "mask": {"polygon": [[16, 16], [36, 16], [36, 36], [16, 36]]},
   "muscles": [{"muscle": "levator-labii-superioris", "states": ["states/nose-1.png", "states/nose-2.png"]}]},
  {"name": "chin", "placement": [20, 50, 24, 10], "mask": {"polygon": [[20, 50], [44, 50], [44, 60], [20, 60]]},
   "muscles": [{"muscle": "mentalis", "states": ["states/chin-1.svg"]}]}
 ]})");
}

void replaceInFile(const fs::path& file, const std::string& from, const std::string& to)
{
    std::ifstream in(file, std::ios::binary);
    std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    const auto at = text.find(from);
    QVERIFY2(at != std::string::npos, from.c_str());
    text.replace(at, from.size(), to);
    writeText(file, text);
}

fs::path sourceDir() { return fs::path(qEnvironmentVariable("COART_SOURCE_DIR").toStdString()); }

std::vector<fs::path> bundledCharacters()
{
    std::vector<fs::path> dirs;
    for (const auto& e : fs::directory_iterator(sourceDir() / "characters"))
        if (fs::exists(e.path() / "manifest.json"))
            dirs.push_back(e.path());
    std::sort(dirs.begin(), dirs.end());
    return dirs;
}

using Run = coart::test::CliRun;

Run coartCli(const QStringList& args) { return coart::test::runCoart(args); }

} // namespace

class TestRender : public QObject {
    Q_OBJECT
private slots:
    // §6: 1.0 inside, a linear ramp to 0 over the last N pixels; the element edge is a boundary.
    void featherProfileIsExact()
    {
        const cv::Mat1f a = featherMask(cv::Mat1b(30, 40, 255), 10);
        QCOMPARE(a.size(), cv::Size(40, 30));
        for (int c = 0; c < 20; ++c) // row 15: the nearest outside pixel is column -1, distance c + 1
            QVERIFY2(std::abs(a(15, c) - std::min(1.0f, (c + 1) / 10.0f)) < 1e-5f, qPrintable(QString::number(c)));
        QCOMPARE(a(15, 39), 0.1f);
        QCOMPARE(a(0, 20), 0.1f);

        // An inner boundary: columns 0..19 outside. At (10, 25): 6 from column 19, 10 from the bottom edge.
        cv::Mat1b half(20, 40, uchar(0));
        half(cv::Rect(20, 0, 20, 20)).setTo(255);
        const cv::Mat1f b = featherMask(half, 10);
        QVERIFY(std::abs(b(10, 25) - 0.6f) < 1e-5f);
        QCOMPARE(b(10, 19), 0.0f);
        QVERIFY(std::abs(b(10, 20) - 0.1f) < 1e-5f);
        QCOMPARE(featherMask(half, 4)(10, 21), 0.5f);        // distance 2 of a 4-pixel ramp
        QCOMPARE(featherMask(half, 0)(10, 20), 1.0f);        // hard mask
        QCOMPARE(featherMask(half, 0)(10, 19), 0.0f);
        QVERIFY(errorOf([&] { featherMask(half, -1); }).find("negative") != std::string::npos);
    }

    // out = (1 − F·A)·dst + F·P with P = Σ w·α·c, A = Σ w·α.
    void blendingArithmetic()
    {
        Character c = flatCharacter({20, 10}, {100, 100, 100, 255}, 0);
        c.regions.push_back(flatRegion("nose", {5, 0, 10, 10}, 8, {{200, 50, 0, 255}, {0, 0, 0, 255}, {200, 50, 0, 128}}));
        const Compositor hard(c);
        const cv::Mat one = hard.compose({{{8, 1, 1.0}}});
        QCOMPARE(one.at<cv::Vec4b>(5, 7), cv::Vec4b(200, 50, 0, 255));
        QCOMPARE(one.at<cv::Vec4b>(5, 2), cv::Vec4b(100, 100, 100, 255)); // outside the placement: the base
        // Sample alpha 128 (0.502): 100 + 0.502·(200 − 100) = 150.2, 100 + 0.502·(50 − 100) = 74.9, 100 − 50.2.
        QCOMPARE(hard.compose({{{8, 3, 1.0}}}).at<cv::Vec4b>(5, 7), cv::Vec4b(150, 75, 50, 255));
        // Two states 0.3 / 0.7: 0.3·200 + 0.7·0 = 60, 0.3·50 = 15.
        QCOMPARE(hard.compose({{{8, 1, 0.3}, {8, 2, 0.7}}}).at<cv::Vec4b>(5, 7), cv::Vec4b(60, 15, 0, 255));
        // Half neutral, half state 1: (100 + 200) / 2 = 150, (100 + 50) / 2 = 75.
        QCOMPARE(hard.compose({{{-1, 0, 0.5}, {8, 1, 0.5}}}).at<cv::Vec4b>(5, 7), cv::Vec4b(150, 75, 50, 255));
        // Any output size: 40x20 is the frame scaled by two.
        const cv::Mat big = hard.compose({{{8, 1, 1.0}}}, {40, 20});
        QCOMPARE(big.size(), cv::Size(40, 20));
        QCOMPARE(big.at<cv::Vec4b>(10, 14), cv::Vec4b(200, 50, 0, 255));
        QCOMPARE(big.at<cv::Vec4b>(10, 2), cv::Vec4b(100, 100, 100, 255));
        // A wider output letterboxes with transparent pixels.
        const cv::Mat wide = hard.compose({{{8, 1, 1.0}}}, {40, 10});
        QCOMPARE(wide.at<cv::Vec4b>(5, 2)[3], uchar(0));
        // Feather 4: the pixel at distance 2 from the element's left edge gets alpha 0.5.
        c.featherPixels = 4;
        const Compositor soft(c);
        QCOMPARE(soft.compose({{{8, 1, 1.0}}}).at<cv::Vec4b>(5, 6), cv::Vec4b(150, 75, 50, 255));
        // A transparent base takes the element's alpha: 0 + 0.5·(255 − 0).
        c.neutral.setTo(cv::Scalar(100, 100, 100, 0));
        const Compositor transparent(c);
        QCOMPARE(transparent.compose({{{8, 1, 1.0}}}).at<cv::Vec4b>(5, 6)[3], uchar(128));
    }

    void compositingOrder()
    {
        Character c = flatCharacter({30, 30}, {100, 100, 100, 255}, 0);
        c.regions.push_back(flatRegion("nose", {0, 0, 20, 20}, 8, {{0, 0, 255, 255}}));
        c.regions.push_back(flatRegion("chin", {10, 10, 20, 20}, 15, {{255, 0, 0, 255}}));
        {
            const Compositor k(c);
            const cv::Mat both = k.compose({{{8, 1, 1.0}}, {{15, 1, 1.0}}});
            QCOMPARE(both.at<cv::Vec4b>(15, 15), cv::Vec4b(255, 0, 0, 255)); // the later region on top
            QCOMPARE(both.at<cv::Vec4b>(5, 5), cv::Vec4b(0, 0, 255, 255));
            // A neutral region is not drawn, so it does not erase the earlier one.
            QCOMPARE(k.compose({{{8, 1, 1.0}}, {}}).at<cv::Vec4b>(15, 15), cv::Vec4b(0, 0, 255, 255));
        }
        std::swap(c.regions[0], c.regions[1]);
        const Compositor swapped(c);
        QCOMPARE(swapped.compose({{{15, 1, 1.0}}, {{8, 1, 1.0}}}).at<cv::Vec4b>(15, 15), cv::Vec4b(0, 0, 255, 255));
        QVERIFY(errorOf([&] { swapped.compose({{}}); }).find("2 regions") != std::string::npos);
        QVERIFY(errorOf([&] { swapped.compose({{{15, 2, 1.0}}, {}}); }).find("no state 2") != std::string::npos);
    }

    // The voice's mouth (issue 25): while a cue other than X is given, the cue's drawing replaces the mouth regions'
    // blend (whatever the face says there), at the mouth regions' place in the order — the chin drawn after them
    // stays on top; G falls back to B when not drawn; X, no cue, or an unfinished set (no F) leave the frame as the
    // face alone makes it; a character without mouth shapes is untouched.
    void voiceShowsTheMouthDrawings()
    {
        const Character c = talkingCharacter(false);
        QCOMPARE(c.mouth.area, cv::Rect(4, 10, 52, 20));
        QVERIFY(c.mouth.talks());
        QCOMPARE(c.mouth.letters(), std::string("ABCDEF"));
        const Compositor k(c);
        const std::vector<RegionMix> smile{{{9, 1, 1.0}}, {{10, 1, 1.0}}, {{15, 1, 1.0}}};
        const cv::Mat face = k.compose(smile);
        QCOMPARE(face.at<cv::Vec4b>(15, 15), cv::Vec4b(0, 255, 0, 255));
        const cv::Mat d = k.compose(smile, MouthShape::D);
        QCOMPARE(d.at<cv::Vec4b>(15, 15), shapeColour('D')); // the drawing, not the smile
        QCOMPARE(d.at<cv::Vec4b>(15, 45), shapeColour('D'));
        QCOMPARE(d.at<cv::Vec4b>(28, 30), cv::Vec4b(255, 0, 0, 255)); // the chin on top
        QCOMPARE(d.at<cv::Vec4b>(2, 2), face.at<cv::Vec4b>(2, 2));     // outside the mouth: the face
        // Feathered like the regions: 2 pixels, so the area's edge pixel is half the drawing, half the frame.
        QCOMPARE(d.at<cv::Vec4b>(15, 4), cv::Vec4b((100 + 30) / 2, 50, 150, 255));
        QCOMPARE(k.compose(smile, MouthShape::G).at<cv::Vec4b>(15, 15), shapeColour('B'));
        QCOMPARE(k.compose(smile, MouthShape::H).at<cv::Vec4b>(15, 15), shapeColour('C'));
        QCOMPARE(cv::norm(k.compose(smile, MouthShape::X), face, cv::NORM_INF), 0.0);
        // With G drawn, G is its own drawing.
        const Character withG = talkingCharacter(true);
        QCOMPARE(Compositor(withG).compose(smile, MouthShape::G).at<cv::Vec4b>(15, 15), shapeColour('G'));
        // Without F the character does not talk with drawings.
        Character unfinished = talkingCharacter(false);
        unfinished.mouth.drawings[static_cast<std::size_t>(MouthShape::F)].image.release();
        QVERIFY(!unfinished.mouth.talks() && !unfinished.mouth.empty());
        QCOMPARE(cv::norm(Compositor(unfinished).compose(smile, MouthShape::D), face, cv::NORM_INF), 0.0);
        Character none = talkingCharacter(false);
        none.mouth = {};
        QCOMPARE(cv::norm(Compositor(none).compose(smile, MouthShape::D), face, cv::NORM_INF), 0.0);
    }

    // What validateCharacter refuses of mouth shapes, each error naming the character and the shape.
    void badMouthShapesAreNamed()
    {
        Character c = talkingCharacter(false);
        c.mouth.drawings[static_cast<std::size_t>(MouthShape::C)].image = cv::Mat(3, 3, CV_8UC4);
        QVERIFY(errorOf([&] { validateCharacter(c); }).find("character \"flat\", mouth shapes, shape C: the drawing must be") == 0);
        c = talkingCharacter(false);
        c.mouth.area = cv::Rect(50, 30, 20, 20);
        QVERIFY(errorOf([&] { validateCharacter(c); }).find("is outside the 60x40 image") != std::string::npos);
        c = talkingCharacter(false);
        c.mouth.area = {};
        QVERIFY(errorOf([&] { validateCharacter(c); }).find("drawings without a mouth area") != std::string::npos);
        Character noMouth = flatCharacter({30, 30}, {1, 2, 3, 255}, 0);
        noMouth.regions.push_back(flatRegion("nose", {0, 0, 20, 20}, 8, {{0, 0, 255, 255}}));
        QVERIFY(errorOf([&] { defaultMouthArea(noMouth); }).find("has no mouth region") != std::string::npos);
    }

    // The pack carries the mouth shapes as mouth/A.png … with the area's mask, pixel for pixel; a pack written
    // before mouth shapes (no "mouth") reads as a character without; a drawing of the wrong size or an unknown
    // shape is refused naming the pack and the entry.
    void packCarriesMouthShapes()
    {
        QTemporaryDir tmp;
        FaceTemplate t = defaultTemplate();
        const Character c = talkingCharacter(true);
        const std::string pack = tmp.filePath("talk.zip").toStdString();
        writeCharacterPack(c, t, pack);
        test::ZipEntries entries = test::readZip(pack);
        const auto has = [&](const std::string& name) {
            return std::any_of(entries.begin(), entries.end(), [&](const auto& e) { return e.first == name; });
        };
        for (const char* name : {"mouth/A.png", "mouth/F.png", "mouth/G.png", "mouth/mask.png"})
            QVERIFY2(has(name), name);
        QVERIFY(!has("mouth/H.png") && !has("mouth/X.png"));
        const Character back = readCharacterPack(pack, t);
        QCOMPARE(back.mouth.area, c.mouth.area);
        QCOMPARE(back.mouth.letters(), std::string("ABCDEFG"));
        QCOMPARE(cv::norm(back.mouth.mask, c.mouth.mask, cv::NORM_INF), 0.0);
        for (const MouthShape s : kMouthShapes)
            if (c.mouth.has(s))
                QCOMPARE(cv::norm(back.mouth.drawings[static_cast<std::size_t>(s)].image,
                                  c.mouth.drawings[static_cast<std::size_t>(s)].image, cv::NORM_INF), 0.0);
        // An older pack: no "mouth" in the manifest.
        Character plain = talkingCharacter(false);
        plain.mouth = {};
        writeCharacterPack(plain, t, tmp.filePath("plain.zip").toStdString());
        QVERIFY(readCharacterPack(tmp.filePath("plain.zip").toStdString(), t).mouth.area.empty());
        // A drawing of another size.
        test::ZipEntries bad = entries;
        std::vector<uchar> small;
        cv::imencode(".png", cv::Mat(4, 4, CV_8UC4, cv::Scalar::all(9)), small);
        test::zipEntry(bad, "mouth/B.png") = small;
        test::writeZip(tmp.filePath("bad.zip").toStdString(), bad);
        std::string e = errorOf([&] { readCharacterPack(tmp.filePath("bad.zip").toStdString(), t); });
        QVERIFY2(e.find("bad.zip: entry \"mouth/B.png\" (mouth shape B): the PNG is 4x4, expected 52x20") !=
                     std::string::npos, e.c_str());
        // An unknown shape letter.
        bad = entries;
        std::string manifest(test::zipEntry(bad, "manifest.json").begin(), test::zipEntry(bad, "manifest.json").end());
        manifest.replace(manifest.find("\"G\""), 3, "\"Q\"");
        test::zipEntry(bad, "manifest.json") = test::bytesOf(manifest);
        test::writeZip(tmp.filePath("q.zip").toStdString(), bad);
        e = errorOf([&] { readCharacterPack(tmp.filePath("q.zip").toStdString(), t); });
        QVERIFY2(e.find("mouth shapes: \"Q\" is not a mouth shape") != std::string::npos, e.c_str());
    }

    // A character folder's "mouth": the shapes' files at the area's size (by default the mouth regions' union),
    // written back by saveCharacterFolder and read again pixel for pixel.
    void folderCarriesMouthShapes()
    {
        QTemporaryDir tmp;
        const fs::path dir = fs::path(tmp.path().toStdString()) / "talk";
        const Character c = talkingCharacter(false);
        saveCharacterFolder(c, defaultTemplate(), dir);
        const Character back = loadCharacterFolder(dir, {});
        QCOMPARE(back.mouth.area, c.mouth.area);
        QCOMPARE(back.mouth.letters(), std::string("ABCDEF"));
        QCOMPARE(cv::norm(back.mouth.drawings[3].image, c.mouth.drawings[3].image, cv::NORM_INF), 0.0);
        // Without "area" and "mask", the default area; a missing shape file names the shape and the file.
        replaceInFile(dir / "manifest.json", "\"area\"", "\"unused\"");
        QCOMPARE(loadCharacterFolder(dir, {}).mouth.area, c.mouth.area);
        replaceInFile(dir / "manifest.json", "mouth/C.png", "mouth/none.png");
        const std::string e = errorOf([&] { loadCharacterFolder(dir, {}); });
        QVERIFY2(e.find("mouth shapes, shape C") != std::string::npos && e.find("none.png") != std::string::npos, e.c_str());
    }

    void mappingForSeveralDiscretisations_data()
    {
        QTest::addColumn<int>("states");
        QTest::addColumn<double>("level");
        QTest::addColumn<int>("nearest");
        QTest::addColumn<int>("lower");
        QTest::addColumn<double>("fraction");
        // level·n: nearest = round half up; lower = floor; fraction = the rest.
        QTest::newRow("1 state, 0.4") << 1 << 0.4 << 0 << 0 << 0.4;
        QTest::newRow("1 state, 0.6") << 1 << 0.6 << 1 << 0 << 0.6;
        QTest::newRow("2 states, 0.24") << 2 << 0.24 << 0 << 0 << 0.48;
        QTest::newRow("2 states, 0.76") << 2 << 0.76 << 2 << 1 << 0.52;
        QTest::newRow("3 states, 0.2") << 3 << 0.2 << 1 << 0 << 0.6;
        QTest::newRow("3 states, 0.5") << 3 << 0.5 << 2 << 1 << 0.5;
        QTest::newRow("3 states, 1.0") << 3 << 1.0 << 3 << 3 << 0.0;
        QTest::newRow("5 states, 0.33") << 5 << 0.33 << 2 << 1 << 0.65;
        QTest::newRow("5 states, 0.0") << 5 << 0.0 << 0 << 0 << 0.0;
        QTest::newRow("4 states, clamped 1.7") << 4 << 1.7 << 4 << 4 << 0.0;
        QTest::newRow("4 states, negative") << 4 << -0.3 << 0 << 0 << 0.0;
        QTest::newRow("4 states, NaN") << 4 << std::nan("") << 0 << 0 << 0.0;
    }
    void mappingForSeveralDiscretisations()
    {
        QFETCH(int, states);
        QFETCH(double, level);
        QFETCH(int, nearest);
        QFETCH(int, lower);
        QFETCH(double, fraction);
        QCOMPARE(nearestState(level, states), nearest);
        const StatePosition p = statePosition(level, states);
        QCOMPARE(p.lower, lower);
        QVERIFY(std::abs(p.fraction - fraction) < 1e-9);
        QCOMPARE(p.upper, std::min(lower + 1, states));
    }

    void regionShowsItsMostActiveMuscle()
    {
        CharacterRegion r; // mouth-left: smile (9) with 3 states, pinch (11) with 2, frown (13) with 5
        r.name = "mouth-left";
        r.muscles = {9, 11, 13};
        r.states = {3, 2, 5};
        std::vector<double> levels(muscleCount(), 0.0);
        QVERIFY(regionMix(r, levels, BlendMode::Hard).empty());
        levels[9] = 0.2;
        levels[13] = 0.5;
        const RegionMix hard = regionMix(r, levels, BlendMode::Hard);
        QCOMPARE(hard.size(), std::size_t(1));
        QCOMPARE(hard[0].muscle, 13); // 0.5 beats 0.2
        QCOMPARE(hard[0].state, 3);   // 0.5·5 = 2.5 → 3
        const RegionMix linear = regionMix(r, levels, BlendMode::Linear);
        QCOMPARE(linear.size(), std::size_t(2));
        QCOMPARE(linear[0].state, 2);
        QCOMPARE(linear[1].state, 3);
        QVERIFY(std::abs(linear[0].weight - 0.5) < 1e-9 && std::abs(linear[1].weight - 0.5) < 1e-9);
        levels = std::vector<double>(muscleCount(), 0.0);
        levels[11] = 0.1; // 0.1·2 = 0.2 of the way from neutral to pinch state 1
        const RegionMix low = regionMix(r, levels, BlendMode::Linear);
        QCOMPARE(low.size(), std::size_t(2));
        QCOMPARE(low[0].state, 0);
        QVERIFY(std::abs(low[0].weight - 0.8) < 1e-9);
        QCOMPARE(low[1].muscle, 11);
        QVERIFY(regionMix(r, levels, BlendMode::Hard).empty()); // 0.2 rounds to neutral
        QVERIFY(errorOf([&] { regionMix(r, {0.1, 0.2}, BlendMode::Hard); }).find("mouth-left") != std::string::npos);
        QCOMPARE(parseBlendMode("linear"), BlendMode::Linear);
        QVERIFY(errorOf([] { parseBlendMode("cubic"); }).find("cubic") != std::string::npos);
    }

    void crossFadeIsLinearInTime()
    {
        StateCrossFade fade(4);
        const std::vector<RegionMix> neutral(1), smile{{{9, 2, 1.0}}};
        QVERIFY(fade.step(neutral)[0].empty());
        for (int t = 1; t <= 4; ++t) {
            const RegionMix& m = fade.step(smile)[0];
            double w = 0;
            for (const auto& s : m)
                if (s.muscle == 9 && s.state == 2)
                    w = s.weight;
            QVERIFY2(std::abs(w - t / 4.0) < 1e-9, qPrintable(QString::number(w)));
        }
        QCOMPARE(fade.step(smile)[0].size(), std::size_t(1)); // arrived: exactly the target
        // Switching back goes the other way over the same four frames.
        const RegionMix& back = fade.step(neutral)[0];
        QCOMPARE(back.size(), std::size_t(2));
        StateCrossFade none(0);
        QCOMPARE(none.step(smile)[0].size(), std::size_t(1));
        QVERIFY(none.step(neutral)[0].empty());
        QVERIFY(errorOf([] { StateCrossFade(-1); }).find("negative") != std::string::npos);
    }

    // Every state of every bundled character renders and differs from neutral inside its region only.
    void bundledCharactersRenderEveryState()
    {
        const std::vector<fs::path> dirs = bundledCharacters();
        QVERIFY2(!dirs.empty(), "no characters/*/manifest.json");
        const FaceTemplate t = defaultTemplate();
        for (const fs::path& dir : dirs) {
            const Character c = loadCharacterFolder(dir, ui::svgRasterizer());
            const Compositor k(c);
            const cv::Mat neutral = k.compose(std::vector<RegionMix>(c.regions.size()));
            QCOMPARE(cv::norm(neutral, c.neutral, cv::NORM_INF), 0.0);
            QCOMPARE(c.regions.size(), t.regions.size()); // every region of the default template
            for (std::size_t ri = 0; ri < c.regions.size(); ++ri) {
                const CharacterRegion& r = c.regions[ri];
                QCOMPARE(r.muscles, t.regions[static_cast<std::size_t>(t.regionIndex(r.name))].muscles);
                cv::Mat1b allowed(c.canvas(), uchar(0));
                cv::Mat1b(k.alpha(ri) > 0).copyTo(allowed(r.placement));
                for (std::size_t mi = 0; mi < r.muscles.size(); ++mi) {
                    QVERIFY2(r.states[mi] >= 3, r.name.c_str());
                    cv::Mat previous = neutral;
                    for (int s = 1; s <= r.states[mi]; ++s) {
                        std::vector<RegionMix> mixes(c.regions.size());
                        mixes[ri] = {{r.muscles[mi], s, 1.0}};
                        const cv::Mat frame = k.compose(mixes);
                        cv::Mat diff, changed;
                        cv::absdiff(frame, neutral, diff);
                        cv::transform(diff, changed, cv::Matx14f(1, 1, 1, 1));
                        const cv::Mat1b differs = changed > 24; // a visible change, not anti-aliasing noise
                        const std::string what = c.name + " " + r.name + " " + t.muscles[static_cast<std::size_t>(r.muscles[mi])].name +
                                                 " state " + std::to_string(s);
                        QVERIFY2(cv::countNonZero(differs) >= 40, what.c_str());
                        QVERIFY2(cv::countNonZero(differs & ~allowed) == 0, what.c_str());
                        QVERIFY2(cv::norm(frame, previous, cv::NORM_L1) > 0, (what + " equals the state before").c_str());
                        previous = frame;
                    }
                }
            }
        }
    }

    // pip talks (issue 25): all nine mouth shapes over its mouth area; each voiced shape changes the mouth visibly
    // and only inside the area, no two shapes look alike, and X (silence) leaves the face as it is.
    void pipHasItsMouthShapes()
    {
        const Character c = loadCharacterFolder(sourceDir() / "characters/pip", ui::svgRasterizer());
        QCOMPARE(c.mouth.letters(), std::string("ABCDEFGHX"));
        QVERIFY(c.mouth.talks());
        QCOMPARE(c.mouth.area, cv::Rect(80, 318, 240, 100));
        const Compositor k(c);
        const std::vector<RegionMix> still(c.regions.size());
        const cv::Mat neutral = k.compose(still);
        cv::Mat1b inside(c.canvas(), uchar(0));
        inside(c.mouth.area).setTo(255);
        std::vector<cv::Mat> shown;
        for (const MouthShape s : kMouthShapes) {
            const cv::Mat frame = k.compose(still, s);
            cv::Mat diff, changed;
            cv::absdiff(frame, neutral, diff);
            cv::transform(diff, changed, cv::Matx14f(1, 1, 1, 1));
            const cv::Mat1b differs = changed > 24;
            const std::string what = std::string("shape ") + shapeLetter(s);
            QVERIFY2(cv::countNonZero(differs & ~inside) == 0, what.c_str());
            if (s == MouthShape::X) {
                QCOMPARE(cv::norm(frame, neutral, cv::NORM_INF), 0.0);
                continue;
            }
            QVERIFY2(cv::countNonZero(differs) >= 150, what.c_str());
            for (std::size_t i = 0; i < shown.size(); ++i)
                QVERIFY2(cv::norm(frame, shown[i], cv::NORM_L1) > 0, (what + " looks like an earlier shape").c_str());
            shown.push_back(frame);
        }
    }

    void characterSheet()
    {
        const Character c = loadCharacterFolder(sourceDir() / "characters/pip", ui::svgRasterizer());
        const cv::Mat sheet = renderCharacterSheet(c, defaultTemplate());
        QCOMPARE(sheet.type(), CV_8UC3);
        int rows = 0;
        for (const auto& r : c.regions)
            rows += static_cast<int>(r.muscles.size());
        QVERIFY(sheet.rows > rows * 100); // a row per muscle
        QVERIFY(sheet.cols >= 4 * 150);   // neutral + at least 3 states
    }

    // QtSvg → BGRA with straight alpha, the viewBox scaled to the requested size.
    void svgRasterizer()
    {
        const std::string svg = "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"10\" height=\"10\" viewBox=\"0 0 10 10\">"
                                "<rect width=\"5\" height=\"10\" fill=\"#ff0000\" fill-opacity=\"0.5\"/></svg>";
        const cv::Mat img = ui::rasterizeSvg(svg, {40, 20});
        QCOMPARE(img.type(), CV_8UC4);
        QCOMPARE(img.size(), cv::Size(40, 20));
        const cv::Vec4b half = img.at<cv::Vec4b>(10, 5);
        QVERIFY2(half[2] >= 253 && half[0] == 0 && std::abs(half[3] - 128) <= 1, "straight alpha, red in channel 2");
        QCOMPARE(img.at<cv::Vec4b>(10, 30)[3], uchar(0)); // the right half of the viewBox is empty
        QVERIFY(ui::rasterizeSvg("<svg><rect", {10, 10}).empty());
        QVERIFY(ui::rasterizeSvg("not svg", {10, 10}).empty());
    }

    void scaledArtKeepsTransparentEdgesClean()
    {
        // An opaque red disc (a hard edge: the soft edges come from the scaling alone) on fully transparent *white*
        // pixels: the colour of a transparent pixel is never seen, so scaled edges must stay red. Resampling the
        // four channels independently mixes the white into the visible edge (a halo): green and blue show where
        // alpha is partial.
        cv::Mat art(64, 64, CV_8UC4, cv::Scalar(255, 255, 255, 0));
        cv::circle(art, {32, 32}, 20, cv::Scalar(0, 0, 255, 255), cv::FILLED, cv::LINE_8);
        for (const cv::Size size : {cv::Size(150, 150), cv::Size(23, 23), cv::Size(100, 40)}) {
            const cv::Mat out = resizeArt(art, size);
            QCOMPARE(out.size(), size);
            QCOMPARE(out.type(), CV_8UC4);
            int partial = 0, worst = 0;
            for (int y = 0; y < out.rows; ++y)
                for (int x = 0; x < out.cols; ++x) {
                    const cv::Vec4b p = out.at<cv::Vec4b>(y, x);
                    if (p[3] == 0)
                        continue;
                    partial += p[3] < 255;
                    // What shows of blue and green over a background: colour × alpha (a pixel of alpha 1/255
                    // may carry any colour, and none of it is seen).
                    worst = std::max({worst, int(std::lround(p[0] * p[3] / 255.0)), int(std::lround(p[1] * p[3] / 255.0))});
                }
            QVERIFY2(partial > 0, "the edge was resampled"); // the test looks at soft edges
            QVERIFY2(worst <= 2, qPrintable(QString("%1x%2: blue/green showing up to %3 at the edge")
                                                .arg(size.width).arg(size.height).arg(worst)));
        }
        // Without alpha, the image is resampled as it is.
        const cv::Mat gray(10, 10, CV_8UC1, cv::Scalar(77));
        QCOMPARE(cv::countNonZero(resizeArt(gray, {20, 5}) != 77), 0);
    }

    void resizingARegionKeepsOrScalesItsArt()
    {
        cv::Mat neutral(120, 120, CV_8UC4, cv::Scalar(40, 80, 120, 255));
        Character c;
        c.name = "box";
        c.neutral = neutral;
        CharacterRegion r;
        r.name = "nose";
        r.placement = {30, 30, 40, 40};
        r.mask = cv::Mat1b(40, 40, uchar(255));
        r.muscles = {0, 1};
        r.states = {1, 1};
        StateSample drawn;
        drawn.muscle = 0;
        drawn.image = cv::Mat(40, 40, CV_8UC4);
        cv::randu(drawn.image, 0, 255);
        r.samples.push_back(drawn);
        StateSample placeholder;
        placeholder.muscle = 1;
        placeholder.image = neutral(r.placement).clone();
        placeholder.provenance.kind = SampleProvenance::Kind::Generated;
        r.samples.push_back(placeholder);

        // Keep: the box grows left and down; the art stays on the canvas where it was.
        CharacterRegion kept = r;
        const cv::Rect grown(20, 30, 50, 60);
        setRegionPlacement(c, kept, grown, PlacementArt::Keep);
        QCOMPARE(kept.placement, grown);
        QCOMPARE(kept.mask.size(), grown.size());
        const cv::Rect common = r.placement & grown;
        QCOMPARE(cv::countNonZero(kept.mask(common - grown.tl()) != 255), 0);
        QCOMPARE(cv::countNonZero(kept.mask), common.area()); // the new area is outside the mask
        cv::Mat d;
        cv::absdiff(kept.sample(0, 1)->image(common - grown.tl()), drawn.image(common - r.placement.tl()), d);
        QCOMPARE(cv::countNonZero(d.reshape(1)), 0);
        cv::absdiff(kept.sample(0, 1)->image(cv::Rect(0, 0, 10, 60)), neutral(cv::Rect(20, 30, 10, 60)), d);
        QCOMPARE(cv::countNonZero(d.reshape(1)), 0); // where the box grew: the neutral face
        cv::absdiff(kept.sample(1, 1)->image, neutral(grown), d);
        QCOMPARE(cv::countNonZero(d.reshape(1)), 0); // a placeholder stays the neutral under its box
        Character withKept = c;
        withKept.regions = {kept};
        validateCharacter(withKept); // throws on a wrongly sized mask or sample

        // Scale: mask and drawing are scaled to the box.
        CharacterRegion scaled = r;
        setRegionPlacement(c, scaled, grown, PlacementArt::Scale);
        QCOMPARE(scaled.mask.size(), grown.size());
        QCOMPARE(cv::countNonZero(scaled.mask), grown.area());
        cv::absdiff(scaled.sample(0, 1)->image, resizeArt(drawn.image, grown.size()), d);
        QCOMPARE(cv::countNonZero(d.reshape(1)), 0);

        // A move carries everything along, in either mode.
        CharacterRegion moved = r;
        setRegionPlacement(c, moved, {10, 50, 40, 40}, PlacementArt::Keep);
        cv::absdiff(moved.sample(0, 1)->image, drawn.image, d);
        QCOMPARE(cv::countNonZero(d.reshape(1)), 0);
        QVERIFY_THROWS_EXCEPTION(Error, setRegionPlacement(c, moved, {100, 100, 40, 40}, PlacementArt::Keep));
    }

    void tinyCharacterLoads()
    {
        QTemporaryDir tmp;
        const fs::path dir = fs::path(tmp.path().toStdString()) / "tiny";
        writeTinyCharacter(dir);
        const Character c = loadCharacterFolder(dir, ui::svgRasterizer());
        QCOMPARE(c.name, std::string("tiny"));
        QCOMPARE(c.featherPixels, 3);
        QCOMPARE(c.regions[0].samples[1].image.at<cv::Vec4b>(5, 5), cv::Vec4b(0, 255, 0, 255)); // BGR → BGRA
        QCOMPARE(c.regions[1].samples[0].image.at<cv::Vec4b>(5, 12), cv::Vec4b(0, 0, 255, 255)); // SVG red
        QCOMPARE(c.regions[1].samples[0].provenance.file, std::string("states/chin-1.svg"));
        // Without a rasteriser the SVG state says so.
        QVERIFY(errorOf([&] { loadCharacterFolder(dir, {}); }).find("no SVG rasteriser") != std::string::npos);
    }

    void badSamplesNameCharacterRegionState_data()
    {
        QTest::addColumn<QString>("from");
        QTest::addColumn<QString>("to");
        QTest::addColumn<QString>("file");    // a file to overwrite instead (when not empty) …
        QTest::addColumn<QByteArray>("content"); // … with this
        QTest::addColumn<QString>("expected");
        const QString nose = "character \"tiny\", region \"nose\", muscle \"levator-labii-superioris\"";
        QTest::newRow("missing state") << "states/nose-2.png\"]" << "states/nose-9.png\"]" << "" << QByteArray()
                                       << nose + " state 2: " + "%1/states/nose-9.png not found";
        QTest::newRow("wrong size") << "" << "" << "wrong-size" << QByteArray() << nose + " state 1: %1/states/nose-1.png is 12x20, expected 20x20";
        QTest::newRow("corrupt png") << "" << "" << "states/nose-2.png" << QByteArray("\x89PNG\r\n\x1a\ngarbage")
                                     << nose + " state 2: %1/states/nose-2.png is a corrupt PNG";
        QTest::newRow("corrupt svg") << "" << "" << "states/chin-1.svg" << QByteArray("<svg xmlns=\"http://www.w3.org/2000/svg\"><rect </sv")
                                     << "character \"tiny\", region \"chin\", muscle \"mentalis\" state 1: %1/states/chin-1.svg is a corrupt SVG";
        QTest::newRow("not an image") << "" << "" << "states/nose-1.png" << QByteArray("hello")
                                      << nose + " state 1: %1/states/nose-1.png is neither a PNG nor an SVG file";
        QTest::newRow("mask outside the image") << "[[20, 50], [44, 50]" << "[[20, 50], [70, 50]" << "" << QByteArray()
                                                << "character \"tiny\", region \"chin\": mask point (70, 50) is outside the 64x64 image";
        QTest::newRow("mask outside the placement") << "[[20, 50], [44, 50]" << "[[20, 50], [50, 50]" << "" << QByteArray()
                                                    << "character \"tiny\", region \"chin\": mask point (50, 50) is outside the region's placement";
        QTest::newRow("placement outside the image") << "[20, 50, 24, 10]" << "[20, 60, 24, 10]" << "" << QByteArray()
                                                     << "character \"tiny\", region \"chin\": placement [20, 60, 24, 10] is outside the 64x64 image";
        QTest::newRow("unknown muscle") << "\"mentalis\"" << "\"mentalys\"" << "" << QByteArray()
                                        << "character \"tiny\", region \"chin\", muscle \"mentalys\": template \"default\" has no such muscle";
        QTest::newRow("muscle of another region") << "\"mentalis\"" << "\"eyelid-left\"" << "" << QByteArray()
                                                  << "muscle \"eyelid-left\": the muscle acts on template region \"eye-left\"";
        QTest::newRow("wrong neutral size") << "[64, 64]" << "[64, 60]" << "" << QByteArray()
                                            << "character \"tiny\", neutral image: %1/neutral.png is 64x64, expected 64x60";
    }
    void badSamplesNameCharacterRegionState()
    {
        QFETCH(QString, from);
        QFETCH(QString, to);
        QFETCH(QString, file);
        QFETCH(QByteArray, content);
        QFETCH(QString, expected);
        QTemporaryDir tmp;
        const fs::path dir = fs::path(tmp.path().toStdString()) / "tiny";
        writeTinyCharacter(dir);
        if (!from.isEmpty())
            replaceInFile(dir / "manifest.json", from.toStdString(), to.toStdString());
        if (file == "wrong-size")
            cv::imwrite((dir / "states/nose-1.png").string(), cv::Mat(20, 12, CV_8UC4, cv::Scalar::all(200)));
        else if (!file.isEmpty())
            writeText(dir / file.toStdString(), content.toStdString());
        const std::string e = errorOf([&] { loadCharacterFolder(dir, ui::svgRasterizer()); });
        const std::string want =
            (expected.contains("%1") ? expected.arg(QString::fromStdString(dir.string())) : expected).toStdString();
        QVERIFY2(e.find(want) != std::string::npos, ("got: " + e + "\nwant: " + want).c_str());
    }

    void badManifest()
    {
        QTemporaryDir tmp;
        const fs::path dir = fs::path(tmp.path().toStdString()) / "tiny";
        writeTinyCharacter(dir);
        writeText(dir / "manifest.json", "{\"format\": \"coart-character\", \"version\": 2}");
        QVERIFY(errorOf([&] { loadCharacterFolder(dir, ui::svgRasterizer()); }).find("unsupported version 2") != std::string::npos);
        writeText(dir / "manifest.json", "{not json");
        QVERIFY(errorOf([&] { loadCharacterFolder(dir, ui::svgRasterizer()); }).find("not valid JSON") != std::string::npos);
        QVERIFY(errorOf([&] { loadCharacterFolder(dir / "nope", ui::svgRasterizer()); }).find("not found") != std::string::npos);
    }

    // The "video rewrite" reconstruction set from drawn canonical frames with known levels.
    void videoExtractedCharacter()
    {
        const FaceTemplate t = defaultTemplate();
        const cv::Size size(t.canonicalSize);
        std::vector<CanonicalFrame> frames;
        // Clip 100: neutral. Clip m: muscle m ramps 0.0, 0.1 … 1.0 (11 frames). Each frame draws a disc in the
        // muscle's region whose radius and grey level grow with the level, so every frame differs.
        auto draw = [&](int muscle, double level) {
            cv::Mat1b img(size, uchar(90));
            cv::putText(img, "face", {40, 110}, cv::FONT_HERSHEY_SIMPLEX, 0.8, cv::Scalar(30), 2);
            if (muscle >= 0) {
                const cv::Mat1b mask = regionMask(t.regions[static_cast<std::size_t>(t.regionOfMuscle(muscle))], size);
                const cv::Rect box = cv::boundingRect(mask);
                const cv::Point centre(box.x + box.width / 2, box.y + box.height / 2);
                cv::circle(img, centre, 2 + static_cast<int>(level * 12), cv::Scalar(100 + 10 * muscle + 100 * level), cv::FILLED);
            }
            return img;
        };
        for (int i = 0; i < 5; ++i)
            frames.push_back({draw(-1, 0), std::vector<double>(muscleCount(), 0.0), 100, i});
        for (int m = 0; m < static_cast<int>(muscleCount()); ++m)
            for (int i = 0; i <= 10; ++i) {
                std::vector<double> levels(muscleCount(), 0.0);
                levels[static_cast<std::size_t>(m)] = i / 10.0;
                frames.push_back({draw(m, i / 10.0), levels, m, i});
            }
        VideoCharacterOptions o;
        o.statesPerMuscle = 3;
        const Character c = extractVideoCharacter("actor-video", t, frames, o);
        QCOMPARE(c.regions.size(), std::size_t(9));
        QCOMPARE(c.neutral.type(), CV_8UC4);
        QCOMPARE(cv::norm(c.neutral, frames[0].image.empty() ? cv::Mat() : [&] {
            cv::Mat bgra;
            cv::cvtColor(frames[0].image, bgra, cv::COLOR_GRAY2BGRA);
            return bgra;
        }(), cv::NORM_INF), 0.0);
        const int expectedFrame[4] = {0, 3, 7, 10}; // levels 1/3, 2/3, 1 → the nearest ramp frames 0.3, 0.7, 1.0
        for (const auto& r : c.regions)
            for (const auto& s : r.samples) {
                QCOMPARE(s.provenance.kind, SampleProvenance::Kind::Clip);
                QCOMPARE(s.provenance.clip, static_cast<long long>(s.muscle));
                QCOMPARE(s.provenance.frame, expectedFrame[s.state]);
                const CanonicalFrame& source = frames[static_cast<std::size_t>(5 + s.muscle * 11 + s.provenance.frame)];
                cv::Mat crop;
                cv::cvtColor(source.image(r.placement), crop, cv::COLOR_GRAY2BGRA);
                QCOMPARE(cv::norm(s.image, crop, cv::NORM_INF), 0.0);
            }
        // Composited, full state 3 of the smile reproduces its frame where the feathered mask is 1.
        const Compositor k(c);
        std::vector<double> levels(muscleCount(), 0.0);
        levels[9] = 1.0;
        const cv::Mat frame = k.compose(characterMix(c, levels, BlendMode::Hard));
        const std::size_t ri = static_cast<std::size_t>(t.regionOfMuscle(9));
        const cv::Rect place = c.regions[ri].placement;
        cv::Mat source;
        cv::cvtColor(frames[5 + 9 * 11 + 10].image, source, cv::COLOR_GRAY2BGRA);
        const cv::Mat1b inner = k.alpha(ri) >= 1.0f;
        QVERIFY(cv::countNonZero(inner) > 100);
        cv::Mat diff;
        cv::absdiff(frame(place), source(place), diff);
        diff.setTo(cv::Scalar::all(0), ~inner);
        QCOMPARE(cv::norm(diff, cv::NORM_INF), 0.0);
        // Outside every region the frame is the neutral one.
        QCOMPARE(frame.at<cv::Vec4b>(2, 2), c.neutral.at<cv::Vec4b>(2, 2));

        // Saved as a folder (PNG art, PNG masks) it loads back pixel for pixel.
        QTemporaryDir tmp;
        const fs::path saved = fs::path(tmp.path().toStdString()) / "actor-video";
        saveCharacterFolder(c, t, saved);
        const Character back = loadCharacterFolder(saved, {});
        QCOMPARE(back.name, c.name);
        QCOMPARE(cv::norm(back.neutral, c.neutral, cv::NORM_INF), 0.0);
        QCOMPARE(back.regions.size(), c.regions.size());
        for (std::size_t r = 0; r < c.regions.size(); ++r) {
            QCOMPARE(back.regions[r].placement, c.regions[r].placement);
            QCOMPARE(cv::norm(back.regions[r].mask, c.regions[r].mask, cv::NORM_INF), 0.0);
            QCOMPARE(back.regions[r].states, c.regions[r].states);
            for (const auto& s : c.regions[r].samples)
                QCOMPARE(cv::norm(back.regions[r].sample(s.muscle, s.state)->image, s.image, cv::NORM_INF), 0.0);
        }

        // A muscle that was never actuated cannot give its states.
        std::vector<CanonicalFrame> partial(frames.begin(), frames.begin() + 5 + 18 * 11); // all but jaw-drop
        const std::string e = errorOf([&] { extractVideoCharacter("actor-video", t, partial, o); });
        QVERIFY2(e.find("region \"chin\", muscle \"jaw-drop\" state 1: no frame near level") != std::string::npos, e.c_str());
        QVERIFY(errorOf([&] { extractVideoCharacter("x", t, {}, o); }).find("no frames") != std::string::npos);
    }

    void curvesDriveFramesToPngAndMp4()
    {
        QTemporaryDir tmp;
        const fs::path dir(tmp.path().toStdString());
        const FaceTemplate t = defaultTemplate();
        std::string header = "frame,time,confidence";
        for (const auto& m : t.muscles)
            header += "," + m.name;
        std::string csv = header + "\n";
        for (int i = 0; i < 12; ++i) {
            csv += std::to_string(i) + "," + std::to_string(i / 24.0) + ",0.9";
            for (int m = 0; m < static_cast<int>(muscleCount()); ++m)
                csv += m == 8 ? "," + std::to_string(i / 11.0) : std::string(",0");
            csv += "\n";
        }
        writeText(dir / "curves.csv", csv);
        const MuscleCurves curves = readCurvesCsv(dir / "curves.csv", t);
        QCOMPARE(curves.levels.size(), std::size_t(12));
        QCOMPARE(curves.framesPerSecond(), 24.0);
        QVERIFY(std::abs(curves.levels[11][8] - 1.0) < 1e-6);

        Character c = flatCharacter({64, 48}, {100, 100, 100, 255}, 2);
        c.regions.push_back(flatRegion("nose", {16, 8, 32, 32}, 8, {{0, 0, 255, 255}, {0, 255, 0, 255}}));
        RenderOptions o;
        std::vector<cv::Mat> frames;
        renderCurves(c, curves, o, [&](int, const cv::Mat& f) { frames.push_back(f); });
        QCOMPARE(frames.size(), std::size_t(12));
        QCOMPARE(frames[0].at<cv::Vec4b>(24, 32), cv::Vec4b(100, 100, 100, 255)); // level 0
        QCOMPARE(frames[11].at<cv::Vec4b>(24, 32), cv::Vec4b(0, 255, 0, 255));    // level 1 → state 2

        FrameWriter pngs((dir / "frames").string(), 24, {64, 48});
        for (const auto& f : frames)
            pngs.write(f);
        QCOMPARE(cv::imread((dir / "frames/frame_00011.png").string(), cv::IMREAD_UNCHANGED).at<cv::Vec4b>(24, 32),
                 cv::Vec4b(0, 255, 0, 255));

        {
            FrameWriter video((dir / "out.mp4").string(), 24, {64, 48});
            for (const auto& f : frames)
                video.write(f);
            QVERIFY(video.isVideo());
        } // closes the MP4
        cv::VideoCapture in((dir / "out.mp4").string(), cv::CAP_FFMPEG);
        QVERIFY(in.isOpened());
        int n = 0;
        for (cv::Mat f; in.read(f);)
            ++n;
        QCOMPARE(n, 12);

        // Bad curves name the file, line and column.
        std::string badRow = "0,0,1,0.5,x";
        for (int m = 2; m < static_cast<int>(muscleCount()); ++m)
            badRow += ",0";
        writeText(dir / "bad.csv", header + "\n" + badRow + "\n");
        QVERIFY(errorOf([&] { readCurvesCsv(dir / "bad.csv", t); }).find("bad.csv:2, frontalis-centre: \"x\" is not a number") != std::string::npos);
        writeText(dir / "short.csv", "frame,time,frontalis-left\n");
        QVERIFY(errorOf([&] { readCurvesCsv(dir / "short.csv", t); }).find("no \"frontalis-centre\" column") != std::string::npos);
        QVERIFY(errorOf([&] { FrameWriter((dir / "odd.mp4").string(), 24, {63, 48}); }).find("even") != std::string::npos);
    }

    void cliSheetAndRender()
    {
        QTemporaryDir tmp;
        const QString folder = QString::fromStdString((sourceDir() / "characters/pip").string());
        const Run sheet = coartCli({"character", "sheet", "--folder", folder, "--out", tmp.filePath("sheet.png")});
        QVERIFY2(sheet.code == 0, sheet.err.constData());
        QVERIFY(!cv::imread(tmp.filePath("sheet.png").toStdString()).empty());

        QFile csv(tmp.filePath("c.csv"));
        QVERIFY(csv.open(QIODevice::WriteOnly));
        QByteArray header = "frame,time";
        for (const auto& m : defaultTemplate().muscles)
            header += "," + QByteArray::fromStdString(m.name);
        csv.write(header + "\n");
        for (int i = 0; i < 6; ++i) {
            QByteArray row = QByteArray::number(i) + "," + QByteArray::number(i / 30.0);
            for (int m = 0; m < static_cast<int>(muscleCount()); ++m)
                row += m == 9 || m == 10 ? "," + QByteArray::number(i / 5.0) : QByteArray(",0");
            csv.write(row + "\n");
        }
        csv.close();
        const Run r = coartCli({"render", "--folder", folder, "--curves", csv.fileName(), "--out", tmp.filePath("o.mp4"),
                                "--size", "200x240", "--blend", "linear"});
        QVERIFY2(r.code == 0, r.err.constData());
        QVERIFY(r.out.contains("6 frames"));
        cv::VideoCapture in(tmp.filePath("o.mp4").toStdString(), cv::CAP_FFMPEG);
        QCOMPARE(static_cast<int>(in.get(cv::CAP_PROP_FRAME_WIDTH)), 200);
        const Run pngs = coartCli({"render", "--folder", folder, "--curves", csv.fileName(), "--out", tmp.filePath("png")});
        QVERIFY2(pngs.code == 0, pngs.err.constData());
        QCOMPARE(QDir(tmp.filePath("png")).entryList({"*.png"}).size(), 6);
        const Run bad = coartCli({"render", "--folder", folder, "--curves", csv.fileName(), "--out", tmp.filePath("x"), "--blend", "cubic"});
        QCOMPARE(bad.code, 1);
        QVERIFY2(bad.err.startsWith("coart render: blend mode \"cubic\""), bad.err.constData());
        // Mouth shapes (issue 25): check lists them; set-mouth is the Mouth shapes pane's twin.
        const Run check = coartCli({"character", "check", folder});
        QVERIFY2(check.out.contains("mouth shapes ABCDEFGHX"), check.out.constData());
        const QString project = tmp.filePath("p.coart");
        QCOMPARE(coartCli({"new", project}).code, 0);
        QCOMPARE(coartCli({"character", "import", project, folder}).code, 0);
        const Run cleared = coartCli({"character", "set-mouth", project, "pip", "--shape", "d", "--clear"});
        QVERIFY2(cleared.code == 0 && cleared.out.contains("mouth shapes ABCEFGHX"), cleared.out.constData());
        QVERIFY(cv::imwrite(tmp.filePath("open.png").toStdString(), cv::Mat(480, 400, CV_8UC3, cv::Scalar(40, 40, 120))));
        const Run set = coartCli({"character", "set-mouth", project, "pip", "--shape", "D", tmp.filePath("open.png")});
        QVERIFY2(set.code == 0 && set.out.contains("(mouth shapes ABCDEFGHX: talks)"), set.out.constData());
        const Run badShape = coartCli({"character", "set-mouth", project, "pip", "--shape", "Q", "--clear"});
        QCOMPARE(badShape.code, 1);
        QVERIFY2(badShape.err.contains("\"Q\" is not a mouth shape") && badShape.err.count('\n') == 1,
                 badShape.err.constData());
        const Run missing = coartCli({"character", "sheet", "--folder", tmp.filePath("none"), "--out", tmp.filePath("s.png")});
        QCOMPARE(missing.code, 1);
        QCOMPARE(missing.err.count('\n'), 1);
    }
};

QTEST_GUILESS_MAIN(TestRender)
#include "test_render.moc"
