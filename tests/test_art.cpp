// Layered art (core/art) end to end: an OpenRaster file written here with plain libzip and a PSD written with
// ImageMagick's own writer import to the expected regions, states and pixels, directly and through
// `coart character import-layered`; truncated, traversing, entity-declaring, hostile and bomb-declaring files are
// refused with one line naming the file, the project's bytes unchanged.
#include "tests/support/CoartProcess.h"
#include "tests/support/ZipEntries.h"
#include "core/Error.h"
#include "core/art/LayerMapping.h"
#include "core/art/LayeredImage.h"
#include "core/art/OpenRasterReader.h"
#include "core/model/FaceTemplate.h"
#include "core/render/Character.h"
#include "core/render/MouthShapes.h"
#include "db/Project.h"

#include <Magick++.h>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>

#include <QTemporaryDir>
#include <QtTest>

#include <filesystem>
#include <fstream>
#include <list>
#include <string>
#include <vector>

namespace {

using namespace coart;
namespace fs = std::filesystem;
using coart::test::bytesOf;
using coart::test::readFileBytes;
using coart::test::ZipEntries;

const cv::Size kCanvas(200, 240);

// A layer to write: path parts are the groups, then the name.
struct ArtLayer {
    std::vector<std::string> groups;
    std::string name;
    cv::Rect rect; ///< where it lies on the canvas (its size and offset)
    cv::Scalar bgra;
    bool hidden = false;
};

CharacterRegion placed(const std::string& region)
{
    const FaceTemplate t = defaultTemplate();
    return placeTemplateRegion(t.regions[static_cast<std::size_t>(t.regionIndex(region))], kCanvas);
}

// The drawing both formats carry: a neutral face, two states of the left smile in nested groups, a gap (state 2
// of the right smile missing, 3 present), a hidden chin state, a sketch layer and a wrongly named one.
std::vector<ArtLayer> drawing()
{
    const cv::Rect mouthLeft = placed("mouth-left").placement, mouthRight = placed("mouth-right").placement,
                   chin = placed("chin").placement;
    const auto grown = [](cv::Rect r, int by) { return cv::Rect(r.x - by, r.y - by, r.width + 2 * by, r.height + 2 * by); };
    return {
        {{}, "sketch", {10, 10, 30, 20}, {0, 0, 0, 255}},
        {{"mouth-left", "zygomaticus-major-left"}, "1", grown(mouthLeft, 4), {0, 0, 200, 255}},
        {{"mouth-left", "zygomaticus-major-left"}, "2", grown(mouthLeft, 2), {0, 200, 0, 255}},
        {{}, "zygomaticus-major-right/1", mouthRight, {200, 0, 0, 255}},
        {{"face"}, "mouth-right/zygomaticus-major-right/3",
         {mouthRight.x + 3, mouthRight.y + 3, mouthRight.width / 2, mouthRight.height / 2}, {50, 60, 70, 255}},
        {{}, "Chin/Mentalis/1", chin, {90, 90, 10, 255}, true},
        {{}, "nose/smile/1", placed("nose").placement, {1, 2, 3, 255}},
        {{}, "neutral", {0, 0, kCanvas.width, kCanvas.height}, {128, 128, 128, 255}},
    };
}

std::vector<uchar> png(const ArtLayer& l)
{
    std::vector<uchar> out;
    cv::imencode(".png", cv::Mat(l.rect.size(), CV_8UC4, l.bgra), out);
    return out;
}

// stack.xml for `layers`, each group a nested <stack>, with `src` overridable for the hostile cases.
std::string stackXml(const std::vector<ArtLayer>& layers, cv::Size canvas,
                     const std::function<std::string(std::size_t)>& src, const std::string& prologue = "")
{
    std::string x = "<?xml version='1.0' encoding='UTF-8'?>\n" + prologue + "<image version=\"0.0.3\" w=\"" +
                    std::to_string(canvas.width) + "\" h=\"" + std::to_string(canvas.height) + "\">\n<stack>\n";
    for (std::size_t i = 0; i < layers.size(); ++i) {
        const auto& l = layers[i];
        for (const auto& g : l.groups)
            x += "<stack name=\"" + g + "\">\n";
        x += "<layer name=\"" + l.name + "\" src=\"" + src(i) + "\" x=\"" + std::to_string(l.rect.x) + "\" y=\"" +
             std::to_string(l.rect.y) + "\"" + (l.hidden ? " visibility=\"hidden\"" : "") + "/>\n";
        for (std::size_t g = 0; g < l.groups.size(); ++g)
            x += "</stack>\n";
    }
    return x + "</stack>\n</image>\n";
}

std::string layerSrc(std::size_t i) { return "data/layer" + std::to_string(i) + ".png"; }

ZipEntries oraEntries(const std::vector<ArtLayer>& layers)
{
    ZipEntries e;
    e.emplace_back("mimetype", bytesOf("image/openraster"));
    e.emplace_back("stack.xml", bytesOf(stackXml(layers, kCanvas, layerSrc)));
    for (std::size_t i = 0; i < layers.size(); ++i)
        e.emplace_back(layerSrc(i), png(layers[i]));
    return e;
}

// The PSD with ImageMagick's writer: the merged image first, then each layer (bottom first, as PSD stores
// them) with its path as its name and its offset as the page.
void writePsd(const std::string& file, const std::vector<ArtLayer>& layers)
{
    Magick::InitializeMagick(nullptr);
    std::list<Magick::Image> images;
    const auto colour = [](const cv::Scalar& c) {
        return Magick::ColorRGB(c[2] / 255.0, c[1] / 255.0, c[0] / 255.0);
    };
    Magick::Image merged(Magick::Geometry(kCanvas.width, kCanvas.height), Magick::Color("gray50"));
    images.push_back(merged);
    for (auto l = layers.rbegin(); l != layers.rend(); ++l) {
        Magick::Image image(Magick::Geometry(l->rect.width, l->rect.height), colour(l->bgra));
        std::string label;
        for (const auto& g : l->groups)
            label += g + "/";
        image.label(label + l->name);
        image.page(Magick::Geometry(l->rect.width, l->rect.height, l->rect.x, l->rect.y));
        images.push_back(image);
    }
    Magick::writeImages(images.begin(), images.end(), "psd:" + file, true);
}

void writeBytes(const std::string& file, const std::vector<uchar>& bytes)
{
    std::ofstream(file, std::ios::binary).write(reinterpret_cast<const char*>(bytes.data()),
                                                static_cast<std::streamsize>(bytes.size()));
}

bool allPixels(const cv::Mat& image, const cv::Scalar& bgra)
{
    cv::Mat diff;
    cv::absdiff(image, bgra, diff);
    return cv::norm(diff, cv::NORM_INF) == 0;
}

const StateSample* sampleOf(const Character& c, const std::string& region, int muscle, int state)
{
    for (const auto& r : c.regions)
        if (r.name == region)
            return r.sample(muscle, state);
    return nullptr;
}

const CharacterRegion& regionOf(const Character& c, const std::string& name)
{
    for (const auto& r : c.regions)
        if (r.name == name)
            return r;
    qFatal("no region %s", name.c_str());
}

} // namespace

class TestArt : public QObject {
    Q_OBJECT

    QTemporaryDir dir_;
    QString path(const QString& name) const { return dir_.filePath(name); }

    // What both formats must give for drawing(): states, pixels, placeholders and the unmatched layers.
    void checkDrawingImport(const LayeredImport& r, const std::string& fileName)
    {
        const FaceTemplate t = defaultTemplate();
        const Character& c = r.character;
        QVERIFY(r.created);
        QCOMPARE(c.canvas(), kCanvas);
        QVERIFY(allPixels(c.neutral, {128, 128, 128, 255}));
        QCOMPARE(c.regions.size(), t.regions.size());
        const int zl = t.muscleIndex("zygomaticus-major-left"), zr = t.muscleIndex("zygomaticus-major-right"),
                  mentalis = t.muscleIndex("mentalis");
        QCOMPARE(regionOf(c, "mouth-left").statesOf(zl), 2);
        QCOMPARE(regionOf(c, "mouth-right").statesOf(zr), 3);
        QCOMPARE(regionOf(c, "chin").statesOf(mentalis), 1);
        // Muscles without layers keep one neutral placeholder state.
        QCOMPARE(regionOf(c, "mouth-left").statesOf(t.muscleIndex("buccinator-left")), 1);
        // Layers larger than the placement are cropped to it; their colour fills the whole sample.
        QVERIFY(allPixels(sampleOf(c, "mouth-left", zl, 1)->image, {0, 0, 200, 255}));
        QVERIFY(allPixels(sampleOf(c, "mouth-left", zl, 2)->image, {0, 200, 0, 255}));
        QVERIFY(allPixels(sampleOf(c, "mouth-right", zr, 1)->image, {200, 0, 0, 255}));
        QVERIFY(allPixels(sampleOf(c, "chin", mentalis, 1)->image, {90, 90, 10, 255})); // hidden layers count
        // A layer smaller than the placement lies at its offset, transparent around it.
        const cv::Mat part = sampleOf(c, "mouth-right", zr, 3)->image;
        QCOMPARE(part.at<cv::Vec4b>(0, 0), cv::Vec4b(0, 0, 0, 0));
        QCOMPARE(part.at<cv::Vec4b>(3, 3), cv::Vec4b(50, 60, 70, 255));
        // State 2 of the right smile had no layer: the neutral under the placement, and listed.
        QVERIFY(allPixels(sampleOf(c, "mouth-right", zr, 2)->image, {128, 128, 128, 255}));
        QCOMPARE(r.placeholders.size(), std::size_t(1));
        QCOMPARE(r.placeholders[0].region, std::string("mouth-right"));
        QCOMPARE(r.placeholders[0].state, 2);
        QCOMPARE(sampleOf(c, "mouth-left", zl, 2)->provenance.file,
                 fileName + "#mouth-left/zygomaticus-major-left/2");
        QCOMPARE(r.mapped.size(), std::size_t(6));
        QCOMPARE(r.unmatched.size(), std::size_t(2));
        for (const auto& u : r.unmatched) {
            if (u.layer == "sketch")
                QVERIFY2(u.reason.find("not named neutral") != std::string::npos, u.reason.c_str());
            else {
                QCOMPARE(u.layer, std::string("nose/smile/1"));
                QVERIFY2(u.reason.find("\"smile\" is not a muscle") != std::string::npos, u.reason.c_str());
                QVERIFY2(u.reason.find("levator-labii-superioris") != std::string::npos, u.reason.c_str());
            }
        }
        validateCharacter(c);
    }

private slots:
    void initTestCase() { QVERIFY(dir_.isValid()); }

    void namingConvention()
    {
        const FaceTemplate t = defaultTemplate();
        std::string why;
        auto target = layerTarget("Face/Mouth Left/zygomaticus_major_left/2.png", t, why);
        QVERIFY2(target, why.c_str());
        QCOMPARE(target->region, std::string("mouth-left"));
        QCOMPARE(target->muscle, t.muscleIndex("zygomaticus-major-left"));
        QCOMPARE(target->state, 2);
        QVERIFY(layerTarget("eyelid-left/1", t, why)->region == "eye-left"); // the region from the muscle
        QVERIFY(layerTarget("characters/pip/neutral", t, why)->kind == LayerTarget::Kind::Neutral);
        QVERIFY(!layerTarget("mouth-right/zygomaticus-major-left/1", t, why));
        QVERIFY2(why.find("is not in region \"mouth-right\" (it is in \"mouth-left\")") != std::string::npos, why.c_str());
        QVERIFY(!layerTarget("mentalis/0", t, why));
        QVERIFY2(why.find("name that layer neutral") != std::string::npos, why.c_str());
        QVERIFY(!layerTarget("mentalis/99", t, why));
        QVERIFY(!layerTarget("mentalis/two", t, why));
        QVERIFY(!layerTarget("", t, why));
    }

    void openRasterImports()
    {
        const QString file = path("drawing.ora");
        coart::test::writeZip(file.toStdString(), oraEntries(drawing()));
        const LayeredImage art = readLayeredFile(file.toStdString());
        QCOMPARE(art.canvas, kCanvas);
        QCOMPARE(art.layers.size(), drawing().size());
        QCOMPARE(art.layers[1].path(), std::string("mouth-left/zygomaticus-major-left/1"));
        QCOMPARE(art.layers[1].offset, drawing()[1].rect.tl());
        QVERIFY(!art.layers[5].visible && art.layers[4].visible);
        checkDrawingImport(importLayeredAsNew(art, "drawn", defaultTemplate()), "drawing.ora");
    }

    // Layers named mouth/A … mouth/X (in a group "mouth" or as one name, any case) are the mouth shapes' drawings,
    // cropped to the default mouth area (the mouth regions' union); a second layer for a shape and an unknown letter
    // are listed as unmatched, and importing into the character again replaces the drawings it names only.
    void mouthLayersAreMouthShapes()
    {
        const FaceTemplate t = defaultTemplate();
        std::string why;
        const auto a = layerTarget("Mouth/a", t, why);
        QVERIFY2(a && a->kind == LayerTarget::Kind::Mouth && a->shape == MouthShape::A, why.c_str());
        QVERIFY(layerTarget("face/mouth/X.png", t, why)->shape == MouthShape::X);
        QVERIFY(!layerTarget("mouth/Q", t, why));
        QVERIFY2(why.find("\"q\" is not one of A-H or X") != std::string::npos, why.c_str());
        const cv::Rect left = placed("mouth-left").placement, right = placed("mouth-right").placement;
        const cv::Rect mouth = left | right;
        std::vector<ArtLayer> layers{{{}, "neutral", {0, 0, kCanvas.width, kCanvas.height}, {128, 128, 128, 255}}};
        for (const char letter : std::string("ABCDEF"))
            layers.push_back({{"mouth"}, std::string(1, letter), mouth, {10.0 * (letter - 'A'), 40, 200, 255}});
        layers.push_back({{}, "mouth/h", mouth, {1, 2, 3, 255}});
        layers.push_back({{}, "mouth/A", mouth, {9, 9, 9, 255}}); // a second A
        layers.push_back({{}, "mouth/z", mouth, {9, 9, 9, 255}});
        const QString file = path("mouths.ora");
        coart::test::writeZip(file.toStdString(), oraEntries(layers));
        const LayeredImport r = importLayeredAsNew(readLayeredFile(file.toStdString()), "talker", t);
        const MouthShapes& m = r.character.mouth;
        QCOMPARE(m.letters(), std::string("ABCDEFH"));
        QVERIFY(m.talks());
        QCOMPARE(m.area, mouth);
        QCOMPARE(m.drawings[3].image.at<cv::Vec4b>(5, 5), cv::Vec4b(30, 40, 200, 255));
        QCOMPARE(m.drawings[0].provenance.file, std::string("mouths.ora#mouth/A"));
        QCOMPARE(r.unmatched.size(), std::size_t(2));
        QVERIFY(r.unmatched[0].reason.find("a second layer for that mouth shape") != std::string::npos);
        // Into the existing character: only D changes.
        const QString update = path("mouth-d.ora");
        coart::test::writeZip(update.toStdString(), oraEntries({{{}, "mouth/D", mouth, {7, 7, 7, 255}}}));
        const LayeredImport again = importLayeredInto(readLayeredFile(update.toStdString()), r.character, t);
        QCOMPARE(again.character.mouth.drawings[3].image.at<cv::Vec4b>(5, 5), cv::Vec4b(7, 7, 7, 255));
        QCOMPARE(cv::norm(again.character.mouth.drawings[2].image, m.drawings[2].image, cv::NORM_INF), 0.0);
    }

    void psdImports()
    {
        const QString file = path("drawing.psd");
        writePsd(file.toStdString(), drawing());
        const LayeredImage art = readLayeredFile(file.toStdString()); // recognised by content
        QCOMPARE(art.canvas, kCanvas);
        QCOMPARE(art.layers.size(), drawing().size());
        QCOMPARE(art.layers[0].path(), std::string("sketch")); // top of the stack first, as in OpenRaster
        QCOMPARE(art.layers[4].path(), std::string("face/mouth-right/zygomaticus-major-right/3"));
        QCOMPARE(art.layers[4].offset, drawing()[4].rect.tl());
        checkDrawingImport(importLayeredAsNew(art, "drawn", defaultTemplate()), "drawing.psd");
    }

    // Without a neutral layer, OpenRaster's mergedimage.png is a new character's neutral face, as a PSD's merged
    // image is (tests/test_psd.cpp); a merged image of another size is not offered.
    void openRasterMergedImageStandsInForNeutral()
    {
        std::vector<ArtLayer> layers = drawing();
        layers.pop_back(); // no neutral
        ZipEntries e = oraEntries(layers);
        cv::Mat merged(kCanvas, CV_8UC3, cv::Scalar(40, 50, 60));
        std::vector<uchar> bytes;
        cv::imencode(".png", merged, bytes);
        e.emplace_back("mergedimage.png", bytes);
        const QString file = path("merged.ora");
        coart::test::writeZip(file.toStdString(), e);
        const LayeredImport r = importLayeredAsNew(readLayeredFile(file.toStdString()), "drawn", defaultTemplate());
        QVERIFY2(r.neutralStandIn.find("the file's merged image is the neutral face") != std::string::npos,
                 r.neutralStandIn.c_str());
        QVERIFY(allPixels(r.character.neutral, {40, 50, 60, 255}));

        cv::imencode(".png", cv::Mat(10, 10, CV_8UC3, cv::Scalar(1, 2, 3)), bytes);
        coart::test::zipEntry(e, "mergedimage.png") = bytes;
        coart::test::writeZip(file.toStdString(), e);
        const LayeredImport bottom = importLayeredAsNew(readLayeredFile(file.toStdString()), "drawn", defaultTemplate());
        QVERIFY2(bottom.neutralStandIn.find("the bottom layer \"nose/smile/1\"") != std::string::npos,
                 bottom.neutralStandIn.c_str());
    }

    void progressAndCancel()
    {
        const QString file = path("progress.ora");
        coart::test::writeZip(file.toStdString(), oraEntries(drawing()));
        std::vector<long long> seen;
        readOpenRaster(file.toStdString(), {}, [&](long long done, long long total) {
            seen.push_back(done);
            return total == static_cast<long long>(drawing().size());
        });
        QCOMPARE(seen.size(), drawing().size() + 1);
        QCOMPARE(seen.back(), static_cast<long long>(drawing().size()));
        QVERIFY_THROWS_EXCEPTION(StepCancelled, readOpenRaster(file.toStdString(), {}, [](long long done, long long) {
            return done < 3;
        }));
    }

    void cliImportsNewThenIntoExisting()
    {
        const QString project = path("cli.coart");
        db::Project::create(project.toStdString());
        const QString file = path("cli.ora");
        coart::test::writeZip(file.toStdString(), oraEntries(drawing()));
        auto r = coart::test::runCoart({"character", "import-layered", project, file, "--name", "drawn"});
        QVERIFY2(r.code == 0, r.err.constData());
        QVERIFY2(r.out.contains("new character \"drawn\""), r.out.constData());
        QVERIFY(r.out.contains("mouth-left/zygomaticus-major-left/2 -> mouth-left/zygomaticus-major-left/2"));
        QVERIFY(r.out.contains("unmatched layers"));
        QVERIFY(r.out.contains("  sketch: not named neutral"));

        // Into the existing character: only the right smile redrawn, with four states; the rest kept.
        const FaceTemplate t = defaultTemplate();
        const cv::Rect mouthRight = placed("mouth-right").placement;
        std::vector<ArtLayer> update;
        for (int k = 1; k <= 4; ++k)
            update.push_back({{"mouth-right", "zygomaticus-major-right"}, std::to_string(k), mouthRight,
                              {double(10 * k), 20, 30, 255}});
        const QString file2 = path("update.ora");
        coart::test::writeZip(file2.toStdString(), oraEntries(update));
        r = coart::test::runCoart({"character", "import-layered", project, file2, "--name", "drawn", "--json"});
        QVERIFY2(r.code == 0, r.err.constData());
        const auto j = nlohmann::json::parse(r.out.toStdString());
        QCOMPARE(j["created"].get<bool>(), false);
        QCOMPARE(j["mapped"].size(), std::size_t(4));
        QCOMPARE(j["unmatched"].size(), std::size_t(0));
        const auto p = db::Project::open(project.toStdString(), db::Project::Access::ReadOnly);
        const Character c = p.characters().load(p.characters().find("drawn")->id);
        const int zr = t.muscleIndex("zygomaticus-major-right"), zl = t.muscleIndex("zygomaticus-major-left");
        QCOMPARE(regionOf(c, "mouth-right").statesOf(zr), 4);
        QVERIFY(allPixels(sampleOf(c, "mouth-right", zr, 4)->image, {40, 20, 30, 255}));
        QCOMPARE(regionOf(c, "mouth-left").statesOf(zl), 2); // untouched by the second file
        QVERIFY(allPixels(sampleOf(c, "mouth-left", zl, 2)->image, {0, 200, 0, 255}));

        // A file of another canvas size does not fit the existing character.
        const QString wide = path("wide.ora");
        ZipEntries e = oraEntries(update);
        coart::test::zipEntry(e, "stack.xml") = bytesOf(stackXml(update, {400, 240}, layerSrc));
        coart::test::writeZip(wide.toStdString(), e);
        const std::vector<uchar> before = readFileBytes(project.toStdString());
        r = coart::test::runCoart({"character", "import-layered", project, wide, "--name", "drawn"});
        QCOMPARE(r.code, 1);
        QVERIFY2(r.err.contains("the canvas is 400x240, character \"drawn\" is 200x240"), r.err.constData());
        QVERIFY(readFileBytes(project.toStdString()) == before);
    }

    void badFilesAreRefused()
    {
        const QString project = path("victim.coart");
        db::Project::create(project.toStdString());
        const std::vector<uchar> before = readFileBytes(project.toStdString());
        const std::vector<ArtLayer> layers = drawing();
        const ZipEntries good = oraEntries(layers);
        const std::vector<uchar> goodOra = [&] {
            coart::test::writeZip(path("good.ora").toStdString(), good);
            return readFileBytes(path("good.ora").toStdString());
        }();
        writePsd(path("good.psd").toStdString(), layers);
        const std::vector<uchar> goodPsd = readFileBytes(path("good.psd").toStdString());

        struct Case {
            std::string name;
            std::vector<uchar> bytes;
            std::vector<std::string> expected; // substrings of the one-line error
        };
        std::vector<Case> cases;
        const auto ora = [&](const std::function<void(ZipEntries&)>& change) {
            ZipEntries e = good;
            change(e);
            const std::string f = path("scratch.ora").toStdString();
            coart::test::writeZip(f, e);
            return readFileBytes(f);
        };
        const auto stack = [&](ZipEntries& e, const std::string& xml) { coart::test::zipEntry(e, "stack.xml") = bytesOf(xml); };
        cases.push_back({"truncated ora", {goodOra.begin(), goodOra.begin() + goodOra.size() / 2}, {"zip"}});
        cases.push_back({"traversing src", ora([&](ZipEntries& e) {
                             stack(e, stackXml(layers, kCanvas, [](std::size_t i) {
                                 return i == 2 ? std::string("../../etc/passwd") : layerSrc(i);
                             }));
                         }),
                         {"stack.xml line", "names an unsafe path \"../../etc/passwd\""}});
        cases.push_back({"absolute src", ora([&](ZipEntries& e) {
                             stack(e, stackXml(layers, kCanvas, [](std::size_t i) {
                                 return i == 0 ? std::string("/tmp/x.png") : layerSrc(i);
                             }));
                         }),
                         {"names an unsafe path \"/tmp/x.png\""}});
        cases.push_back({"missing src", ora([&](ZipEntries& e) {
                             stack(e, stackXml(layers, kCanvas, [](std::size_t i) {
                                 return i == 1 ? std::string("data/nothing.png") : layerSrc(i);
                             }));
                         }),
                         {"names \"data/nothing.png\", which is not in the file"}});
        cases.push_back({"entity bomb", ora([&](ZipEntries& e) {
                             stack(e, stackXml(layers, kCanvas, layerSrc,
                                               "<!DOCTYPE image [<!ENTITY a \"aaaaaaaaaa\"><!ENTITY b \"&a;&a;&a;&a;\">]>\n"));
                         }),
                         {"a DOCTYPE is not allowed in stack.xml"}});
        cases.push_back({"broken xml", ora([&](ZipEntries& e) { stack(e, "<image w=\"10\" h=\"10\"><stack><layer"); }),
                         {"stack.xml line 1", "column"}});
        cases.push_back({"hostile zip entry", ora([](ZipEntries& e) { e.emplace_back("data/../../evil.png", bytesOf("x")); }),
                         {"entry \"data/../../evil.png\": unsafe name"}});
        cases.push_back({"not openraster", ora([](ZipEntries& e) { coart::test::zipEntry(e, "mimetype") = bytesOf("application/zip"); }),
                         {"not an OpenRaster file (mimetype is \"application/zip\")"}});
        cases.push_back({"huge canvas", ora([&](ZipEntries& e) { stack(e, stackXml(layers, {100000, 100000}, layerSrc)); }),
                         {"the canvas is 100000x100000, larger than"}});
        // A layer PNG whose header declares 20000x20000 (the rest of it is a small image): refused from the header,
        // before the decoder would allocate 1.6 GB.
        cases.push_back({"huge declared layer", ora([&](ZipEntries& e) {
                             auto& b = coart::test::zipEntry(e, layerSrc(3));
                             for (int at : {16, 20}) {
                                 b[at] = 0; b[at + 1] = 0; b[at + 2] = 0x4e; b[at + 3] = 0x20; // 20000
                             }
                         }),
                         {"layer \"zygomaticus-major-right/1\"", "is 20000x20000, larger than"}});
        cases.push_back({"corrupt layer png", ora([&](ZipEntries& e) {
                             auto& b = coart::test::zipEntry(e, layerSrc(1));
                             for (std::size_t i = 40; i < b.size(); ++i)
                                 b[i] = uchar(i * 7);
                         }),
                         {"layer \"mouth-left/zygomaticus-major-left/1\"", "corrupt PNG"}});
        // Without a neutral layer the bottom layer stands in (test_psd); without any layer nothing can.
        cases.push_back({"no layer at all", ora([&](ZipEntries& e) { stack(e, stackXml({}, kCanvas, layerSrc)); }),
                         {"no layer named \"neutral\", and no merged image or layer to stand in"}});
        cases.push_back({"truncated psd", {goodPsd.begin(), goodPsd.begin() + goodPsd.size() * 2 / 3}, {"PSD"}});
        // Cut inside the merged image that closes the file: ImageMagick alone reads this without a warning.
        cases.push_back({"psd cut in the merged image", {goodPsd.begin(), goodPsd.end() - 100},
                         {"truncated PSD (the merged image data runs past the end of the file"}});
        cases.push_back({"truncated psd header", {goodPsd.begin(), goodPsd.begin() + 30}, {"truncated PSD"}});
        cases.push_back({"huge psd canvas", [&] {
                             std::vector<uchar> b = goodPsd;
                             b[14] = 0; b[15] = 0x01; b[16] = 0x86; b[17] = 0xa0; // height 100000
                             return b;
                         }(),
                         {"the canvas is 200x100000, larger than"}});
        cases.push_back({"neither", bytesOf("GIF89a and then some"), {"not a layered file"}});

        for (const Case& c : cases) {
            const QString bad = path(QString::fromStdString("bad-" + c.name).replace(' ', '-'));
            writeBytes(bad.toStdString(), c.bytes);
            const auto r = coart::test::runCoart({"character", "import-layered", project, bad, "--name", "x"});
            QVERIFY2(r.code == 1, (c.name + ": " + r.out.toStdString()).c_str());
            const QList<QByteArray> lines = r.err.trimmed().split('\n');
            QVERIFY2(lines.last().startsWith("coart character import-layered: " + bad.toUtf8() + ": "),
                     (c.name + ": " + r.err.toStdString()).c_str());
            for (const auto& e : c.expected)
                QVERIFY2(lines.last().contains(e.c_str()), (c.name + ": " + r.err.toStdString()).c_str());
            QVERIFY2(readFileBytes(project.toStdString()) == before, c.name.c_str());
        }
    }
};

QTEST_GUILESS_MAIN(TestArt)
#include "test_art.moc"
