// The studio's own PSD/PSB reader (core/art/PsdReader.h): files written byte by byte here (tests/support/
// PsdWriter.h) in every compression x depth x colour mode, PSD and PSB, read back to exact pixel values; layer
// groups, Unicode names, masks, opacity and hidden layers; ImageMagick's writer as an independent second source;
// every prefix of a file and each kind of malformed file refused with a message naming the file and the problem;
// a file without a layer named neutral imported with its merged image (or its bottom layer) as the neutral face.
#include "tests/support/CoartProcess.h"
#include "tests/support/PsdWriter.h"
#include "core/Error.h"
#include "core/art/LayerMapping.h"
#include "core/art/LayeredImage.h"
#include "core/art/PsdReader.h"
#include "core/model/FaceTemplate.h"
#include "core/render/Character.h"
#include "db/Project.h"

#include <Magick++.h>

#include <QTemporaryDir>
#include <QtTest>

#include <cmath>
#include <filesystem>
#include <functional>
#include <fstream>
#include <limits>
#include <list>
#include <string>
#include <vector>

namespace {

using namespace coart;
using coart::test::PsdLayerSpec;
using coart::test::PsdPlane;
using coart::test::PsdSpec;
using coart::test::groupEnd;
using coart::test::groupRecord;
using coart::test::pixelLayer;
namespace fs = std::filesystem;

// Sample values of each depth in the file's units, and the 8-bit values the reader must make of them: as a colour
// (32-bit float is linear light, sRGB-encoded) and as transparency or a mask (scaled as is). Chosen at the edges
// of rounding: 16-bit 128 → 0.498 → 0 and 129 → 0.502 → 1; 32-bit values outside [0, 1] and NaN clamp.
struct Levels {
    std::vector<double> samples;
    std::vector<int> colour, linear;
};

Levels levelsOf(int depth)
{
    switch (depth) {
    case 1:
        return {{0, 1}, {255, 0}, {255, 0}};
    case 16:
        return {{0, 65535, 128, 129, 32896, 257 * 77, 1000}, {0, 255, 0, 1, 128, 77, 4}, {0, 255, 0, 1, 128, 77, 4}};
    case 32:
        return {{0.0, 1.0, 0.5, 0.18, 2.0, -0.5, 0.002, std::numeric_limits<double>::quiet_NaN()},
                {0, 255, 188, 118, 255, 0, 7, 0},
                {0, 255, 128, 46, 255, 0, 1, 0}};
    default:
        return {{0, 1, 127, 128, 254, 255, 37}, {0, 1, 127, 128, 254, 255, 37}, {0, 1, 127, 128, 254, 255, 37}};
    }
}

// Which level a pixel of channel `c` holds: a pattern that changes along rows (prediction, PackBits literals)
// and between rows and channels.
std::size_t levelAt(int x, int y, int c, std::size_t n) { return std::size_t(x + 3 * y + 2 * c + 20) % n; }

PsdPlane patterned(int id, cv::Size size, const Levels& l, int salt)
{
    PsdPlane p{id, {}};
    for (int y = 0; y < size.height; ++y)
        for (int x = 0; x < size.width; ++x)
            p.samples.push_back(l.samples[levelAt(x, y, id + salt, l.samples.size())]);
    return p;
}

const char* const kCompressions[] = {"raw", "packbits", "zip", "zip-prediction"};

int colourChannels(int mode) { return mode == 3 ? 3 : mode == 4 ? 4 : 1; }

// The palette of the indexed files: entry i is (i, 255 - i, 7i mod 256); 37 is the transparent one.
std::vector<std::uint8_t> palette()
{
    std::vector<std::uint8_t> p(768);
    for (int i = 0; i < 256; ++i) {
        p[std::size_t(i)] = std::uint8_t(i);
        p[std::size_t(256 + i)] = std::uint8_t(255 - i);
        p[std::size_t(512 + i)] = std::uint8_t((7 * i) % 256);
    }
    return p;
}
constexpr int kTransparentIndex = 37;

// The BGR the reader must give a pixel whose colour channels hold the 8-bit values `v` (as eightBit made them).
cv::Vec3b expectedColour(int mode, const std::vector<int>& v)
{
    const auto ink = [](int s, int k) { return static_cast<uchar>(std::lround(s * k / 255.0)); };
    switch (mode) {
    case 3: return {uchar(v[2]), uchar(v[1]), uchar(v[0])};
    case 4: return {ink(v[2], v[3]), ink(v[1], v[3]), ink(v[0], v[3])}; // stored inverted: 255 is no ink
    case 2: return {uchar((7 * v[0]) % 256), uchar(255 - v[0]), uchar(v[0])};
    default: return {uchar(v[0]), uchar(v[0]), uchar(v[0])};
    }
}

// Expected BGRA of pixel (x, y) of a plane set made by `patterned` with `salt`, alpha aside.
cv::Vec4b expectedPixel(int mode, const Levels& l, int x, int y, int salt)
{
    std::vector<int> v;
    for (int c = 0; c < colourChannels(mode); ++c)
        v.push_back(l.colour[levelAt(x, y, c + salt, l.samples.size())]);
    const cv::Vec3b bgr = expectedColour(mode, v);
    const bool transparent = mode == 2 && v[0] == kTransparentIndex;
    return {bgr[0], bgr[1], bgr[2], uchar(transparent ? 0 : 255)};
}

// The drawing every case writes, bottom first as a PSD stores it:
//   neutral (full canvas)
//   group mouth-left (visible) > group zygomaticus-major-left (hidden) > "1" (transparency, mask, opacity),
//                                                                         "2" (hidden itself)
//   group sketches > "ébauche ✓" (a Unicode name)
const cv::Size kCanvas(9, 5);
const cv::Rect kState(2, 1, 5, 3), kMask(3, 0, 4, 3);
constexpr int kOpacity = 200;

PsdSpec drawing(int version, int mode, int depth, int compression)
{
    const Levels l = levelsOf(depth);
    PsdSpec s;
    s.version = version;
    s.mode = mode;
    s.depth = depth;
    s.canvas = kCanvas;
    s.compression = compression;
    s.layersInBlock = depth > 8; // where Photoshop keeps the layers of 16- and 32-bit files
    if (mode == 2) {
        s.palette = palette();
        s.transparentIndex = kTransparentIndex;
    }
    const auto colours = [&](cv::Size size, int salt) {
        std::vector<PsdPlane> planes;
        for (int c = 0; c < colourChannels(mode); ++c)
            planes.push_back(patterned(c, size, l, salt));
        return planes;
    };
    for (const PsdPlane& p : colours(kCanvas, 5))
        s.merged.push_back(p);
    if (mode == 0) // bitmap files have no layers
        return s;
    PsdLayerSpec neutral = pixelLayer("neutral", {0, 0, kCanvas.width, kCanvas.height}, colours(kCanvas, 0));
    neutral.unicodeName = false; // the Pascal name only
    PsdLayerSpec one = pixelLayer("1", kState, colours(kState.size(), 1));
    one.channels.insert(one.channels.begin(), patterned(-1, kState.size(), l, 3));
    one.channels.push_back(patterned(-2, kMask.size(), l, 7));
    one.maskRect = kMask;
    one.maskDefault = 255;
    one.opacity = kOpacity;
    PsdLayerSpec two = pixelLayer("2", kState, colours(kState.size(), 2));
    two.hidden = true;
    const PsdLayerSpec sketch = pixelLayer("ébauche ✓", {-2, 3, 4, 4}, colours({4, 4}, 4));
    s.layers = {neutral,       groupEnd(), groupEnd(), one, two, groupRecord("zygomaticus-major-left", true),
                groupRecord("mouth-left"), groupEnd(), sketch, groupRecord("sketches")};
    return s;
}

std::string modeName(int mode)
{
    switch (mode) {
    case 0: return "bitmap";
    case 1: return "grey";
    case 2: return "indexed";
    case 4: return "cmyk";
    default: return "rgb";
    }
}

// The message of the coart::Error that `read` throws; "" when it reads.
std::string refusal(const std::function<void()>& read)
{
    try {
        read();
    } catch (const Error& e) {
        return e.what();
    }
    return {};
}

bool samePixels(const cv::Mat& a, const cv::Mat& b)
{
    return a.size() == b.size() && a.type() == b.type() && cv::norm(a, b, cv::NORM_INF) == 0;
}

class TestPsd : public QObject {
    Q_OBJECT
    QTemporaryDir dir_;

    std::string path(const std::string& name) const { return (fs::path(dir_.path().toStdString()) / name).string(); }

    std::string written(const std::string& name, const std::vector<std::uint8_t>& bytes) const
    {
        const std::string f = path(name);
        std::ofstream(f, std::ios::binary).write(reinterpret_cast<const char*>(bytes.data()), std::streamsize(bytes.size()));
        return f;
    }

private slots:
    void initTestCase() { QVERIFY(dir_.isValid()); }

    void everyCompressionDepthAndMode_data()
    {
        QTest::addColumn<int>("version");
        QTest::addColumn<int>("mode");
        QTest::addColumn<int>("depth");
        QTest::addColumn<int>("compression");
        const std::pair<int, int> modes[] = {{3, 8}, {3, 16}, {3, 32}, {1, 8}, {1, 16}, {1, 32},
                                             {4, 8}, {4, 16}, {2, 8},  {0, 1}};
        for (int version : {1, 2})
            for (const auto& [mode, depth] : modes)
                for (int compression : {0, 1, 2, 3}) {
                    if (depth == 1 && compression == 3)
                        continue; // prediction is not defined for 1-bit rows
                    const std::string name = std::string(version == 1 ? "psd" : "psb") + " " + modeName(mode) + " " +
                                             std::to_string(depth) + "-bit " +
                                             kCompressions[compression];
                    QTest::newRow(name.c_str()) << version << mode << depth << compression;
                }
    }

    void everyCompressionDepthAndMode()
    {
        QFETCH(int, version);
        QFETCH(int, mode);
        QFETCH(int, depth);
        QFETCH(int, compression);
        const std::string file = path("case.psd");
        coart::test::writePsdFile(file, drawing(version, mode, depth, compression));
        const LayeredImage art = readLayeredFile(file);
        const Levels l = levelsOf(depth);
        QCOMPARE(art.canvas, kCanvas);
        QCOMPARE(art.merged.size(), kCanvas);
        for (int y = 0; y < kCanvas.height; ++y)
            for (int x = 0; x < kCanvas.width; ++x)
                QCOMPARE(art.merged.at<cv::Vec4b>(y, x), expectedPixel(mode, l, x, y, 5));
        if (mode == 0) {
            QCOMPARE(art.layers.size(), std::size_t(1));
            QCOMPARE(art.layers[0].name, std::string("background"));
            QVERIFY(samePixels(art.layers[0].image, art.merged));
            return;
        }
        QCOMPARE(art.layers.size(), std::size_t(4)); // the group records are no layers
        QCOMPARE(art.layers[0].path(), std::string("sketches/ébauche ✓"));
        QCOMPARE(art.layers[1].path(), std::string("mouth-left/zygomaticus-major-left/2"));
        QCOMPARE(art.layers[2].path(), std::string("mouth-left/zygomaticus-major-left/1"));
        QCOMPARE(art.layers[3].path(), std::string("neutral"));
        QVERIFY(art.layers[0].visible && art.layers[3].visible);
        QVERIFY(!art.layers[1].visible); // hidden itself
        QVERIFY(!art.layers[2].visible); // in a hidden group
        QCOMPARE(art.layers[0].offset, cv::Point(-2, 3));
        QCOMPARE(art.layers[0].image.size(), cv::Size(4, 4));

        const Layer& neutral = art.layers[3];
        QCOMPARE(neutral.offset, cv::Point(0, 0));
        for (int y = 0; y < kCanvas.height; ++y)
            for (int x = 0; x < kCanvas.width; ++x)
                QCOMPARE(neutral.image.at<cv::Vec4b>(y, x), expectedPixel(mode, l, x, y, 0));

        // State 1: colour as stored; alpha = transparency x mask (255 outside the mask's rectangle) x opacity.
        const Layer& one = art.layers[2];
        QCOMPARE(one.offset, kState.tl());
        QCOMPARE(one.image.size(), kState.size());
        for (int y = 0; y < kState.height; ++y)
            for (int x = 0; x < kState.width; ++x) {
                cv::Vec4b want = expectedPixel(mode, l, x, y, 1);
                const int t = l.linear[levelAt(x, y, -1 + 3, l.samples.size())];
                const cv::Point canvas = kState.tl() + cv::Point(x, y);
                const int m = kMask.contains(canvas)
                                  ? l.linear[levelAt(canvas.x - kMask.x, canvas.y - kMask.y, -2 + 7, l.samples.size())]
                                  : 255;
                want[3] = uchar(std::lround(want[3] / 255.0 * t * m * kOpacity / (255.0 * 255.0)));
                QCOMPARE(one.image.at<cv::Vec4b>(y, x), want);
            }
    }

    void fillOpacityAndDisabledMask()
    {
        PsdSpec s = drawing(1, 3, 8, 1);
        PsdLayerSpec& one = s.layers[3];
        one.fill = 51;              // 20 %
        one.maskDisabled = true;    // the mask is kept but not applied
        one.channels[0] = coart::test::flatPlane(-1, kState.size(), 255);
        one.opacity = 255;
        const std::string file = path("fill.psd");
        coart::test::writePsdFile(file, s);
        const LayeredImage art = readLayeredFile(file);
        cv::Mat alpha;
        cv::extractChannel(art.layers[2].image, alpha, 3);
        QCOMPARE(cv::countNonZero(alpha != 51), 0);
    }

    // A layer with a vector mask and a pixel mask: the pixel mask is the "real" one (-3, its own rectangle and
    // default colour after the user mask's parameters), and it is the one applied.
    void realMaskIsApplied()
    {
        PsdSpec s = drawing(1, 3, 8, 3);
        PsdLayerSpec& one = s.layers[3];
        one.channels[0] = coart::test::flatPlane(-1, kState.size(), 255);
        one.opacity = 255;
        one.maskParameters = true;
        const cv::Rect real(2, 1, 2, 3);
        one.realMaskRect = real;
        one.realMaskDefault = 0;
        one.channels.push_back(coart::test::flatPlane(-3, real.size(), 100));
        const std::string file = path("real.psd");
        coart::test::writePsdFile(file, s);
        const LayeredImage art = readLayeredFile(file);
        const Layer& layer = art.layers[2];
        for (int y = 0; y < kState.height; ++y)
            for (int x = 0; x < kState.width; ++x)
                QCOMPARE(int(layer.image.at<cv::Vec4b>(y, x)[3]), real.contains(kState.tl() + cv::Point(x, y)) ? 100 : 0);
    }

    void eightBitLayersInAnLayrBlockAndNegativeCount()
    {
        PsdSpec s = drawing(1, 3, 8, 2);
        s.layersInBlock = true;
        s.negativeLayerCount = true; // the merged image's fourth channel is its transparency
        s.merged.push_back(coart::test::flatPlane(3, kCanvas, 64));
        const std::string file = path("layr.psd");
        coart::test::writePsdFile(file, s);
        const LayeredImage art = readLayeredFile(file);
        QCOMPARE(art.layers.size(), std::size_t(4));
        cv::Mat alpha;
        cv::extractChannel(art.merged, alpha, 3);
        QCOMPARE(cv::countNonZero(alpha != 64), 0);
    }

    // A merged image Photoshop marks as not real (saved without Maximize Compatibility) is not offered.
    void mergedImageNotRealIsLeftOut()
    {
        PsdSpec s = drawing(1, 3, 8, 1);
        s.realMerged = false;
        const std::string file = path("notreal.psd");
        coart::test::writePsdFile(file, s);
        QVERIFY(readLayeredFile(file).merged.empty());
        s.realMerged = true;
        coart::test::writePsdFile(file, s);
        QVERIFY(!readLayeredFile(file).merged.empty());
    }

    // ImageMagick's own PSD writer (8- and 16-bit, PackBits, and ZIP where it writes it) against ImageMagick's own
    // reading of what it wrote: the two readers agree on every pixel.
    void agreesWithImageMagick_data()
    {
        QTest::addColumn<int>("depth");
        QTest::addColumn<bool>("zip");
        QTest::newRow("8-bit packbits") << 8 << false;
        QTest::newRow("16-bit packbits") << 16 << false;
        QTest::newRow("8-bit zip") << 8 << true;
        QTest::newRow("16-bit zip") << 16 << true;
    }

    void agreesWithImageMagick()
    {
        QFETCH(int, depth);
        QFETCH(bool, zip);
        Magick::InitializeMagick(nullptr);
        const std::string file = path("magick.psd");
        std::list<Magick::Image> images;
        const auto gradient = [&](int w, int h, int seed) {
            cv::Mat m(h, w, CV_16UC3);
            for (int y = 0; y < h; ++y)
                for (int x = 0; x < w; ++x)
                    m.at<cv::Vec3w>(y, x) = {ushort((x * 4099 + seed) % 65536), ushort((y * 7919 + seed * 3) % 65536),
                                             ushort(((x + y) * 331 + seed) % 65536)};
            Magick::Image image(static_cast<std::size_t>(w), static_cast<std::size_t>(h), "RGB", Magick::ShortPixel,
                                m.data);
            image.depth(static_cast<std::size_t>(depth));
            if (zip)
                image.compressType(Magick::ZipCompression);
            return image;
        };
        images.push_back(gradient(31, 17, 1));
        Magick::Image a = gradient(12, 9, 2);
        a.label("mouth-left/zygomaticus-major-left/1");
        a.page(Magick::Geometry(12, 9, 3, 4));
        images.push_back(a);
        Magick::Image b = gradient(20, 5, 3);
        b.label("neutral");
        b.page(Magick::Geometry(20, 5, 10, 12));
        images.push_back(b);
        Magick::writeImages(images.begin(), images.end(), "psd:" + file, true);

        std::list<Magick::Image> back;
        Magick::readImages(&back, file);
        const LayeredImage art = readLayeredFile(file);
        QCOMPARE(art.layers.size(), back.size() - 1);
        const auto bgra = [](Magick::Image& image) {
            cv::Mat out(static_cast<int>(image.rows()), static_cast<int>(image.columns()), CV_8UC4);
            image.write(0, 0, image.columns(), image.rows(), "BGRA", Magick::CharPixel, out.data);
            return out;
        };
        auto it = back.begin();
        QVERIFY(samePixels(art.merged, bgra(*it)));
        // ImageMagick lists the layers bottom first, the reader top first.
        for (std::size_t i = art.layers.size(); i-- > 0;) {
            ++it;
            QCOMPARE(art.layers[i].name, it->attribute("label"));
            QCOMPARE(art.layers[i].offset, cv::Point(int(it->page().xOff()), int(it->page().yOff())));
            QVERIFY2(samePixels(art.layers[i].image, bgra(*it)), art.layers[i].name.c_str());
        }
    }

    // A Photoshop file drawn without the naming convention: no layer named neutral. A new character takes the
    // merged image as its neutral face (or, without a real merged image, the bottom layer that names no state),
    // and the CLI says so on stderr instead of refusing.
    void withoutNeutralLayerTheMergedImageStandsIn()
    {
        const cv::Size canvas(200, 240);
        const FaceTemplate t = defaultTemplate();
        const cv::Rect mouth = placeTemplateRegion(t.regions[std::size_t(t.regionIndex("mouth-left"))], canvas).placement;
        PsdSpec s;
        s.canvas = canvas;
        s.merged = {coart::test::flatPlane(0, canvas, 30), coart::test::flatPlane(1, canvas, 20),
                    coart::test::flatPlane(2, canvas, 10)};
        const auto flat = [](const std::string& name, cv::Rect r, double v) {
            return pixelLayer(name, r, {coart::test::flatPlane(0, r.size(), v), coart::test::flatPlane(1, r.size(), v),
                                        coart::test::flatPlane(2, r.size(), v)});
        };
        s.layers = {flat("Background", {0, 0, canvas.width, canvas.height}, 90), flat("Layer 1", {5, 5, 10, 10}, 1),
                    flat("zygomaticus-major-left/1", mouth, 200)};
        const auto neutralOf = [&](const std::string& project) {
            const auto p = db::Project::open(project, db::Project::Access::ReadOnly);
            return p.characters().load(p.characters().find("drawn")->id).neutral;
        };
        const auto allOf = [](const cv::Mat& m, cv::Vec4b v) {
            cv::Mat diff;
            cv::absdiff(m, cv::Scalar(v[0], v[1], v[2], v[3]), diff);
            return m.type() == CV_8UC4 && cv::norm(diff, cv::NORM_INF) == 0;
        };

        std::string file = path("no-neutral.psd");
        coart::test::writePsdFile(file, s);
        const LayeredImport direct = importLayeredAsNew(readLayeredFile(file), "drawn", t);
        QVERIFY2(direct.neutralStandIn.find("no layer named \"neutral\": the file's merged image is the neutral face") !=
                     std::string::npos, direct.neutralStandIn.c_str());
        QVERIFY(allOf(direct.character.neutral, {10, 20, 30, 255}));
        QCOMPARE(direct.unmatched.size(), std::size_t(2)); // Background and Layer 1 stay for the artist
        std::string project = path("merged.coart");
        db::Project::create(project);
        auto r = coart::test::runCoart({"character", "import-layered", QString::fromStdString(project),
                                        QString::fromStdString(file), "--name", "drawn"});
        QVERIFY2(r.code == 0, r.err.constData());
        QVERIFY2(r.err.contains("coart character import-layered: " + QByteArray::fromStdString(file) +
                                ": no layer named \"neutral\": the file's merged image is the neutral face"),
                 r.err.constData());
        QVERIFY(allOf(neutralOf(project), {10, 20, 30, 255}));

        // Saved without Maximize Compatibility: no real merged image, the bottom layer stands in.
        s.realMerged = false;
        file = path("no-merged.psd");
        coart::test::writePsdFile(file, s);
        const LayeredImport bottom = importLayeredAsNew(readLayeredFile(file), "drawn", t);
        QVERIFY2(bottom.neutralStandIn.find("the bottom layer \"Background\" is the neutral face") != std::string::npos,
                 bottom.neutralStandIn.c_str());
        QVERIFY(allOf(bottom.character.neutral, {90, 90, 90, 255}));
        QCOMPARE(bottom.unmatched.size(), std::size_t(1));
        QCOMPARE(bottom.unmatched[0].layer, std::string("Layer 1"));
        project = path("bottom.coart");
        db::Project::create(project);
        r = coart::test::runCoart({"character", "import-layered", QString::fromStdString(project),
                                   QString::fromStdString(file), "--name", "drawn", "--json"});
        QVERIFY2(r.code == 0, r.err.constData());
        QVERIFY2(r.err.contains("the bottom layer \"Background\" is the neutral face"), r.err.constData());
        QVERIFY(r.out.contains("\"neutral_stand_in\""));
        QVERIFY(allOf(neutralOf(project), {90, 90, 90, 255}));

        // A layer named neutral is still the neutral face, and nothing is said.
        s.layers[1].name = "neutral";
        file = path("with-neutral.psd");
        coart::test::writePsdFile(file, s);
        const LayeredImport named = importLayeredAsNew(readLayeredFile(file), "drawn", t);
        QVERIFY(named.neutralStandIn.empty());
    }

    // The caller's limits (the studio's are LayeredLimits' defaults) refuse before decoding.
    void limitsAreChecked()
    {
        const std::string file = path("limits.psd");
        coart::test::writePsdFile(file, drawing(1, 3, 8, 1));
        const auto contains = [](const std::string& what, const std::string& part) {
            return what.find(part) != std::string::npos;
        };
        LayeredLimits small;
        small.maxSide = 8;
        std::string why = refusal([&] { (void)readPsd(file, small); });
        QVERIFY2(contains(why, "the canvas is 9x5, larger than the 8 pixels a side"), why.c_str());
        LayeredLimits few;
        few.maxLayers = 3;
        why = refusal([&] { (void)readPsd(file, few); });
        QVERIFY2(contains(why, "10 layers, more than the 3 allowed"), why.c_str());
        LayeredLimits sized;
        sized.maxFileBytes = 100;
        why = refusal([&] { (void)readPsd(file, sized); });
        QVERIFY2(contains(why, "bytes, larger than the 100 allowed"), why.c_str());
        std::vector<long long> seen;
        (void)readPsd(file, {}, [&](long long done, long long total) {
            seen.push_back(done);
            return total == 10;
        });
        QCOMPARE(seen.back(), 10LL);
        QVERIFY_THROWS_EXCEPTION(StepCancelled, readPsd(file, {}, [](long long done, long long) { return done < 4; }));
    }

    // Every cut of a small file is refused with a message naming it, never a crash or a partial image.
    void everyPrefixIsRefused()
    {
        for (const PsdSpec& s : {drawing(1, 3, 8, 1), drawing(2, 3, 16, 3), drawing(1, 4, 16, 2)}) {
            const std::vector<std::uint8_t> good = coart::test::psdBytes(s);
            for (std::size_t n = 0; n < good.size(); ++n) {
                const std::string file = written("prefix.psd", {good.begin(), good.begin() + std::ptrdiff_t(n)});
                const std::string why = refusal([&] { (void)readPsd(file); });
                QVERIFY2(why.starts_with(file + ": "),
                         ("a cut at byte " + std::to_string(n) + " of " + std::to_string(good.size()) + ": " + why).c_str());
            }
        }
    }

    void malformedFilesAreRefused_data()
    {
        QTest::addColumn<QByteArray>("bytes");
        QTest::addColumn<QString>("expected");
        const std::vector<std::uint8_t> good = coart::test::psdBytes(drawing(1, 3, 8, 0));
        const auto with = [&](std::size_t at, std::initializer_list<std::uint8_t> b) {
            std::vector<std::uint8_t> v = good;
            std::copy(b.begin(), b.end(), v.begin() + std::ptrdiff_t(at));
            return QByteArray(reinterpret_cast<const char*>(v.data()), qsizetype(v.size()));
        };
        const auto spec = [](const std::function<void(PsdSpec&)>& change) {
            PsdSpec s = drawing(1, 3, 8, 1);
            change(s);
            const std::vector<std::uint8_t> v = coart::test::psdBytes(s);
            return QByteArray(reinterpret_cast<const char*>(v.data()), qsizetype(v.size()));
        };
        QTest::newRow("bad signature") << with(0, {'8', 'B', 'P', 'X'}) << "not a PSD file (no 8BPS signature)";
        QTest::newRow("version 3") << with(4, {0, 3}) << "PSD version 3 is neither PSD (1) nor PSB (2)";
        QTest::newRow("depth 24") << with(22, {0, 24}) << "PSD depth 24 is not 1, 8, 16 or 32 bits";
        QTest::newRow("lab") << with(24, {0, 9}) << "the Lab colour mode is not supported";
        QTest::newRow("no channels") << with(12, {0, 0}) << "0 channels, not 1 to 56";
        QTest::newRow("huge canvas") << with(14, {0, 1, 0x86, 0xa0}) << "the canvas is 9x100000, larger than";
        QTest::newRow("32-bit cmyk") << spec([](PsdSpec& s) { s.mode = 4; s.depth = 32; })
                                     << "a 32-bit CMYK PSD is not a combination Photoshop writes";
        QTest::newRow("indexed without palette") << spec([](PsdSpec& s) {
            s.mode = 2;
            s.merged.resize(1);
            for (auto& l : s.layers)
                if (!l.channels.empty())
                    l.channels.erase(std::remove_if(l.channels.begin(), l.channels.end(),
                                                    [](const PsdPlane& p) { return p.id == 1 || p.id == 2; }),
                                     l.channels.end());
        }) << "indexed-colour PSD with a 0-byte palette (768 expected)";
        QTest::newRow("unknown compression") << spec([](PsdSpec& s) { s.compression = 7; })
                                             << "compression 7 is none of raw (0), PackBits (1), ZIP (2), ZIP with prediction (3)";
        QTest::newRow("huge layer") << spec([](PsdSpec& s) { s.layers[0].rect = {0, 0, 20000, 20000}; s.layers[0].channels.clear(); })
                                    << "layer \"neutral\" is 20000x20000, larger than";
        QTest::newRow("missing colour channel") << spec([](PsdSpec& s) { s.layers[0].channels.pop_back(); })
                                                << "layer \"neutral\": no colour channel 2";
        QTest::newRow("too many layers") << spec([](PsdSpec& s) {
            s.layers.resize(600, groupEnd());
        }) << "600 layers, more than the 512 allowed";
        // Lengths that lie: the layer section's, a channel's, a PackBits row count, a ZIP stream.
        const std::vector<std::uint8_t> rle = coart::test::psdBytes(drawing(1, 3, 8, 1));
        const auto rleWith = [&](const std::function<void(std::vector<std::uint8_t>&)>& change) {
            std::vector<std::uint8_t> v = rle;
            change(v);
            return QByteArray(reinterpret_cast<const char*>(v.data()), qsizetype(v.size()));
        };
        // The first channel's data follows the records: its row table starts with the neutral's row counts.
        const std::size_t header = 26, layerSection = header + 4 + 0 + 4 + 24; // the resources: 24 bytes (4000 "plug-in")
        QTest::newRow("layer section past the end") << rleWith([&](auto& v) {
            v[layerSection] = 0x7f;
        }) << "truncated PSD (the layer and mask section runs past the end of the file";
        QTest::newRow("blend signature") << rleWith([&](auto& v) {
            const std::size_t firstRecord = layerSection + 4 + 4 + 2;
            const std::size_t sig = firstRecord + 16 + 2 + 3 * 6;
            v[sig] = 'X';
        }) << "layer record 0: blend mode signature \"XBIM\", not \"8BIM\"";
        QTest::newRow("inverted bounds") << rleWith([&](auto& v) {
            const std::size_t firstRecord = layerSection + 4 + 4 + 2;
            v[firstRecord + 8] = 0xff; // bottom < 0
        }) << "layer record 0: its bounds are inverted";
        QTest::newRow("channel past its section") << rleWith([&](auto& v) {
            const std::size_t firstRecord = layerSection + 4 + 4 + 2;
            v[firstRecord + 16 + 2 + 2] = 0x7f; // channel 0's length
        }) << "truncated PSD (the layer channel data runs past the end of the layer info";
        QTest::newRow("packbits row count lies") << [&] {
            PsdSpec s = drawing(1, 3, 8, 1);
            s.layers.clear(); // flattened: the merged image's row table follows the empty layer section
            std::vector<std::uint8_t> v = coart::test::psdBytes(s);
            v[layerSection + 4 + 2] = 0;
            v[layerSection + 4 + 3] = 1; // row 0: 1 byte for 9
            return QByteArray(reinterpret_cast<const char*>(v.data()), qsizetype(v.size()));
        }() << "the merged image: PackBits row 0 declares 1 bytes, fewer than any encoding of 9 bytes takes";
        QTest::newRow("corrupt zip") << [&] {
            std::vector<std::uint8_t> v = coart::test::psdBytes(drawing(1, 3, 8, 2));
            const std::size_t firstRecord = layerSection + 4 + 4 + 2;
            // The neutral's first channel follows all ten records; find its zlib header (0x78 0xda) instead.
            for (std::size_t i = firstRecord; i + 8 < v.size(); ++i)
                if (v[i] == 0 && v[i + 1] == 2 && v[i + 2] == 0x78 && v[i + 3] == 0xda) {
                    for (std::size_t k = i + 4; k < i + 8; ++k)
                        v[k] = 0xff;
                    break;
                }
            return QByteArray(reinterpret_cast<const char*>(v.data()), qsizetype(v.size()));
        }() << "layer \"neutral\": channel 0: the ZIP data is corrupt after";
    }

    void malformedFilesAreRefused()
    {
        QFETCH(QByteArray, bytes);
        QFETCH(QString, expected);
        const std::string file = written("bad.psd", {bytes.begin(), bytes.end()});
        const std::string why = refusal([&] { (void)readPsd(file); });
        QVERIFY2(why.starts_with(file + ": "), why.c_str());
        QVERIFY2(why.find(expected.toStdString()) != std::string::npos, why.c_str());
    }
};

} // namespace

QTEST_GUILESS_MAIN(TestPsd)
#include "test_psd.moc"
