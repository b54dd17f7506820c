// core/model: the default template, its JSON form and validation, region masks and sampling.
#include "core/Error.h"
#include "core/io/Csv.h"
#include "core/model/CanonicalFace.h"
#include "core/model/FaceTemplate.h"
#include "core/model/RegionMask.h"
#include "core/model/RegionSampler.h"
#include "core/model/TemplateJson.h"

#include <nlohmann/json.hpp>
#include <opencv2/imgproc.hpp>

#include <QtTest>

#include <set>

using namespace coart;

class TestModel : public QObject {
    Q_OBJECT
private slots:
    void defaultTemplateMatchesThePaper()
    {
        const FaceTemplate t = defaultTemplate();
        // The paper's 16 muscles and 9 gestures, then the jaw (beyond the paper): 3 muscles, 1 gesture.
        QCOMPARE(t.muscles.size(), std::size_t(19));
        QCOMPARE(t.gestures.size(), std::size_t(10));
        QCOMPARE(t.regions.size(), std::size_t(9));
        validateTemplate(t);
        // Fig. 3: gesture → muscles, then mouth-open → the jaw's muscles in both mouth regions and the chin.
        const std::vector<std::vector<int>> fig3 = {{0, 1, 2}, {4, 5}, {6, 7}, {9, 10}, {13, 14},
                                                    {11, 12}, {3},     {15},   {8},     {16, 17, 18}};
        for (std::size_t g = 0; g < fig3.size(); ++g)
            QCOMPARE(t.gestures[g].muscles, fig3[g]);
        QCOMPARE(t.gestures[9].name, std::string("mouth-open"));
        QCOMPARE(t.regionOfMuscle(t.muscleIndex("lips-apart-left")), t.regionIndex("mouth-left"));
        QCOMPARE(t.regionOfMuscle(t.muscleIndex("lips-apart-right")), t.regionIndex("mouth-right"));
        QCOMPARE(t.regionOfMuscle(t.muscleIndex("jaw-drop")), t.regionIndex("chin"));
        // Every muscle is trained by exactly one gesture and belongs to exactly one region.
        for (int m = 0; m < static_cast<int>(t.muscles.size()); ++m) {
            int gestures = 0;
            for (const auto& g : t.gestures)
                gestures += std::count(g.muscles.begin(), g.muscles.end(), m);
            QCOMPARE(gestures, 1);
            QVERIFY(t.regionOfMuscle(m) >= 0);
        }
        QCOMPARE(t.regions[static_cast<std::size_t>(t.regionIndex("brow-centre"))].muscles, (std::vector<int>{1, 3}));
        QCOMPARE(t.regions[static_cast<std::size_t>(t.regionIndex("mouth-right"))].muscles,
                 (std::vector<int>{10, 12, 14, 17}));
        QCOMPARE(t.regions[static_cast<std::size_t>(t.regionIndex("chin"))].muscles, (std::vector<int>{15, 18}));
    }

    void defaultMasksSurroundTheirFeatures()
    {
        const FaceTemplate t = defaultTemplate();
        const cv::Size size = t.canonicalSize;
        struct Anchor {
            const char* region;
            cv::Point2d at;
        };
        const Anchor anchors[] = {{"eye-left", canonical::kEyeLeft},    {"eye-right", canonical::kEyeRight},
                                  {"nose", {0.5, 0.52}},                {"mouth-left", canonical::kMouthLeft},
                                  {"mouth-right", canonical::kMouthRight}, {"chin", {0.5, 0.91}}};
        for (const auto& a : anchors) {
            const cv::Mat1b mask = regionMask(t.regions[static_cast<std::size_t>(t.regionIndex(a.region))], size);
            const cv::Point2d p = canonical::toPixels(a.at, size);
            QVERIFY2(mask(cvRound(p.y), cvRound(p.x)) == 255, a.region);
            QVERIFY2(mask(0, 0) == 0, a.region);
            QVERIFY(cv::countNonZero(mask) > 500);
        }
        // The left eye mask lies on the image's left half.
        const cv::Mat1b left = regionMask(t.regions[static_cast<std::size_t>(t.regionIndex("eye-left"))], size);
        QCOMPARE(cv::countNonZero(left.colRange(size.width / 2, size.width)), 0);
    }

    void jsonRoundTrip()
    {
        FaceTemplate t = defaultTemplate();
        // One region with an explicit (painted) mask to exercise the run-length form.
        cv::Mat1b mask(t.canonicalSize, uchar(0));
        cv::rectangle(mask, cv::Rect(10, 20, 30, 15), cv::Scalar(255), cv::FILLED);
        t.regions[5].mask = mask;
        const std::string text = writeTemplateJson(t);
        const FaceTemplate back = readTemplateJson(text);
        QCOMPARE(back.name, t.name);
        QCOMPARE(back.canonicalSize, t.canonicalSize);
        QCOMPARE(back.muscles.size(), t.muscles.size());
        for (std::size_t i = 0; i < t.muscles.size(); ++i)
            QCOMPARE(back.muscles[i].name, t.muscles[i].name);
        for (std::size_t i = 0; i < t.gestures.size(); ++i)
            QCOMPARE(back.gestures[i].muscles, t.gestures[i].muscles);
        for (std::size_t i = 0; i < t.regions.size(); ++i) {
            QCOMPARE(back.regions[i].muscles, t.regions[i].muscles);
            const cv::Mat1b a = regionMask(t.regions[i], t.canonicalSize);
            const cv::Mat1b b = regionMask(back.regions[i], t.canonicalSize);
            QCOMPARE(cv::countNonZero(a != b), 0);
        }
        QCOMPARE(writeTemplateJson(back), text);
    }

    void musclesByName()
    {
        nlohmann::json j = templateToJson(defaultTemplate());
        j["regions"][0]["muscles"] = {"frontalis-left"};
        QCOMPARE(templateFromJson(j).regions[0].muscles, std::vector<int>{0});
    }

    void invalidTemplates_data()
    {
        QTest::addColumn<QString>("patch");
        QTest::addColumn<QString>("message");
        QTest::newRow("unknown muscle index") << R"({"regions":{"0":{"muscles":[0,42]}}})" << "unknown muscle index 42";
        QTest::newRow("unknown muscle name") << R"({"regions":{"0":{"muscles":["nope"]}}})" << "unknown muscle \"nope\"";
        QTest::newRow("empty region") << R"({"regions":{"0":{"muscles":[]}}})" << "has no muscles";
        QTest::newRow("duplicate region") << R"({"regions":{"1":{"name":"forehead-left"}}})"
                                          << "duplicate region name \"forehead-left\"";
        QTest::newRow("duplicate muscle") << R"({"muscles":{"1":{"name":"frontalis-left"}}})"
                                          << "duplicate muscle name";
        QTest::newRow("muscle in two regions") << R"({"regions":{"1":{"muscles":[0]}}})" << "is in two regions";
        QTest::newRow("wrong format") << R"({"format":"something-else"})" << "not a CoArt template";
        QTest::newRow("newer version") << R"({"version":99})" << "version 99 is not supported";
        QTest::newRow("comma in a muscle name") << R"({"muscles":{"3":{"name":"corrugator,supercilii"}}})"
                                                << "muscle name \"corrugator,supercilii\" has characters outside";
        QTest::newRow("space in a region name") << R"({"regions":{"4":{"name":"eye left"}}})"
                                                << "region name \"eye left\" has characters outside";
        QTest::newRow("control byte in a gesture name") << "{\"gestures\":{\"2\":{\"name\":\"blink\\u0007\"}}}"
                                                        << "gesture name \"blink\\x07\"";
        QTest::newRow("tiny polygon") << R"({"regions":{"2":{"polygon":[[0.1,0.1]]}}})" << "polygon of at least 3";
    }
    void invalidTemplates()
    {
        QFETCH(QString, patch);
        QFETCH(QString, message);
        nlohmann::json j = templateToJson(defaultTemplate());
        // Apply the patch: objects keyed by array index replace fields of that element.
        const nlohmann::json p = nlohmann::json::parse(patch.toStdString());
        for (auto it = p.begin(); it != p.end(); ++it) {
            if (it.value().is_object() && j[it.key()].is_array())
                for (auto e = it.value().begin(); e != it.value().end(); ++e)
                    j[it.key()][static_cast<std::size_t>(std::stoi(e.key()))].update(e.value());
            else
                j[it.key()] = it.value();
        }
        try {
            templateFromJson(j, "bad.json");
            QFAIL("no error");
        } catch (const Error& e) {
            const QString what = e.what();
            QVERIFY2(what.startsWith("bad.json: "), qPrintable(what));
            QVERIFY2(what.contains(message), qPrintable(what));
        }
    }

    void csvCellsRoundTrip()
    {
        // What needs quoting is quoted and read back exactly; plain cells are left as they are.
        const std::vector<std::string> cells = {"frame", "a,b", "say \"hi\"", " edge ", "", "0.5", "x\ry"};
        const std::string line = csvLine(cells);
        QCOMPARE(QString::fromStdString(line), QString("frame,\"a,b\",\"say \"\"hi\"\"\",\" edge \",,0.5,\"x\ry\""));
        QVERIFY(splitCsvLine(line) == cells);
        QVERIFY(splitCsvLine("1,2,\r") == (std::vector<std::string>{"1", "2", ""}));
        QVERIFY(splitCsvLine("") == std::vector<std::string>{""});
        for (const char* bad : {"1,\"open", "\"a\"b,2"}) {
            try {
                splitCsvLine(bad);
                QFAIL(bad);
            } catch (const Error& e) {
                QVERIFY2(QString(e.what()).contains("quote"), e.what());
            }
        }
    }

    void notJson()
    {
        QVERIFY_THROWS_EXCEPTION(Error, readTemplateJson("{ nope", "x.json"));
        QVERIFY_THROWS_EXCEPTION(Error, loadTemplateFile("/nonexistent/template.json"));
    }

    void maskRuns()
    {
        cv::Mat1b m(7, 9, uchar(0));
        m(0, 0) = 255;
        m(3, 4) = 255;
        m(6, 8) = 255;
        const std::vector<int> runs = encodeMaskRuns(m);
        QCOMPARE(runs.front(), 0); // starts inside
        QCOMPARE(cv::countNonZero(decodeMaskRuns(runs, m.size()) != m), 0);
        QVERIFY_THROWS_EXCEPTION(Error, decodeMaskRuns({5, 3}, m.size()));
        QVERIFY_THROWS_EXCEPTION(Error, decodeMaskRuns({-1, 64}, m.size()));
    }

    void sampler()
    {
        cv::Mat1b mask(4, 5, uchar(0));
        mask(1, 1) = mask(1, 3) = mask(2, 0) = 255;
        const RegionSampler s("r", mask);
        QCOMPARE(s.dimension(), 3);
        cv::Mat1f img(4, 5);
        for (int i = 0; i < 20; ++i)
            img(i) = static_cast<float>(i);
        const Eigen::VectorXd x = s.sample(img);
        QCOMPARE(x[0], 6.0); // horizontal scan order
        QCOMPARE(x[1], 8.0);
        QCOMPARE(x[2], 10.0);
        cv::Mat1b img8(4, 5, uchar(3));
        QCOMPARE(s.sample(img8)[2], 3.0);
        QVERIFY_THROWS_EXCEPTION(Error, s.sample(cv::Mat1f(5, 5, 0.f)));
        QVERIFY_THROWS_EXCEPTION(Error, s.sample(cv::Mat3f(4, 5)));
        img(1, 3) = std::numeric_limits<float>::quiet_NaN();
        QVERIFY_THROWS_EXCEPTION(Error, s.sample(img));
        QVERIFY_THROWS_EXCEPTION(Error, RegionSampler("empty", cv::Mat1b(4, 4, uchar(0))));
    }
};

QTEST_APPLESS_MAIN(TestModel)
#include "test_model.moc"
