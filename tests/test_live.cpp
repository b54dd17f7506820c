// Live output over OSC (issue 8): HOST:PORT parsing, the muscle → blendshape mapping and its JSON file, and the
// sender's messages as a real liblo receiver on this machine gets them, in both address schemes; with the voice's
// mouth cue, its VRM visemes and jawOpen (issue 25).
#include "core/Error.h"
#include "core/live/BlendshapeMapping.h"
#include "core/live/BlendshapeMappingJson.h"
#include "core/live/FramePacer.h"
#include "core/live/OscEndpoint.h"
#include "core/live/OscSender.h"
#include "core/analyze/VoiceMouth.h"
#include "core/model/FaceTemplate.h"
#include "tests/support/OscReceiver.h"

#include <QTemporaryDir>
#include <QtTest>

#include <algorithm>

#include <fstream>
#include <map>

namespace {

using namespace coart;
using coart::test::OscReceived;
using coart::test::OscReceiver;

// The error message of `f`, or "" when it does not throw coart::Error.
template <typename F>
std::string errorOf(F&& f)
{
    try {
        f();
    } catch (const Error& e) {
        return e.what();
    }
    return {};
}

// Distinct levels per muscle, so a value sent under the wrong name shows.
FrameAnalysis analysisWithLevels(const FaceTemplate& t)
{
    FrameAnalysis a;
    for (std::size_t m = 0; m < t.muscles.size(); ++m)
        a.levels.push_back(0.03 + 0.06 * static_cast<double>(m));
    a.regions.resize(t.regions.size());
    return a;
}

double level(const FaceTemplate& t, const FrameAnalysis& a, const char* muscle)
{
    const int i = t.muscleIndex(muscle);
    if (i < 0)
        qFatal("no muscle %s", muscle);
    return a.levels[static_cast<std::size_t>(i)];
}

float asFloat(const OscReceived& m, std::size_t i) { return std::get<float>(m.args.at(i)); }
int asInt(const OscReceived& m, std::size_t i) { return std::get<int>(m.args.at(i)); }
std::string asString(const OscReceived& m, std::size_t i) { return std::get<std::string>(m.args.at(i)); }

OscSenderOptions optionsTo(const OscReceiver& r, OscScheme scheme)
{
    OscSenderOptions o;
    o.endpoint = {"127.0.0.1", r.port()};
    o.scheme = scheme;
    return o;
}

} // namespace

class TestLive : public QObject {
    Q_OBJECT
private:
    QTemporaryDir dir_;
    const FaceTemplate template_ = defaultTemplate();

    std::string writeFile(const QString& name, const std::string& text)
    {
        const std::string path = dir_.filePath(name).toStdString();
        std::ofstream(path, std::ios::binary) << text;
        return path;
    }

private slots:
    void parseEndpoint_data()
    {
        QTest::addColumn<QString>("text");
        QTest::addColumn<QString>("host");
        QTest::addColumn<int>("port");
        QTest::newRow("ipv4") << "127.0.0.1:39539" << "127.0.0.1" << 39539;
        QTest::newRow("name") << "localhost:9000" << "localhost" << 9000;
        QTest::newRow("ipv6") << "[::1]:39540" << "::1" << 39540;
        QTest::newRow("highest port") << "10.0.0.2:65535" << "10.0.0.2" << 65535;
    }
    void parseEndpoint()
    {
        QFETCH(QString, text);
        QFETCH(QString, host);
        QFETCH(int, port);
        const OscEndpoint e = parseOscEndpoint(text.toStdString());
        QCOMPARE(QString::fromStdString(e.host), host);
        QCOMPARE(e.port, port);
        QCOMPARE(QString::fromStdString(formatOscEndpoint(e)), text);
    }

    void parseEndpointErrors_data()
    {
        QTest::addColumn<QString>("text");
        QTest::addColumn<QString>("reason");
        QTest::newRow("empty") << "" << "expected HOST:PORT";
        QTest::newRow("no port") << "127.0.0.1" << "expected HOST:PORT";
        QTest::newRow("empty host") << ":9000" << "the host is empty";
        QTest::newRow("empty port") << "localhost:" << "the port is empty";
        QTest::newRow("word port") << "localhost:osc" << "\"osc\" is not a number";
        QTest::newRow("negative port") << "localhost:-1" << "is not a number";
        QTest::newRow("port 0") << "localhost:0" << "outside 1..65535";
        QTest::newRow("port too big") << "localhost:65536" << "outside 1..65535";
        QTest::newRow("huge port") << "localhost:99999999999" << "is not a number";
        QTest::newRow("bare ipv6") << "::1:9000" << "needs brackets";
        QTest::newRow("unclosed ipv6") << "[::1:9000" << "missing ']'";
        QTest::newRow("ipv6 no colon") << "[::1]9000" << "expected HOST:PORT";
        QTest::newRow("space in host") << "my host:9000" << "white space";
    }
    void parseEndpointErrors()
    {
        QFETCH(QString, text);
        QFETCH(QString, reason);
        const QString message = QString::fromStdString(errorOf([&] { parseOscEndpoint(text.toStdString()); }));
        QVERIFY2(message.contains("OSC address \"" + text + "\""), qPrintable(message));
        QVERIFY2(message.contains(reason), qPrintable(message));
    }

    void defaultMappingCoversTheTemplate()
    {
        const BlendshapeMapping m = defaultBlendshapeMapping();
        validateBlendshapeMapping(m, template_, "default");
        QCOMPARE(m.muscles.size(), template_.muscles.size());
        for (const auto& muscle : template_.muscles) {
            const auto it = std::find_if(m.muscles.begin(), m.muscles.end(),
                                         [&](const MuscleBlendshapes& e) { return e.muscle == muscle.name; });
            QVERIFY2(it != m.muscles.end() && !it->targets.empty(), muscle.name.c_str());
        }
        // For another template: its muscles in its order, defaults where the names match, empty lists elsewhere.
        FaceTemplate other = template_;
        other.muscles = {{"jaw", "jaw drop"}, {"eyelid-left", "blink"}};
        const BlendshapeMapping forOther = defaultBlendshapeMapping(other);
        QCOMPARE(forOther.muscles.size(), std::size_t(2));
        QCOMPARE(forOther.muscles[0].muscle, std::string("jaw"));
        QVERIFY(forOther.muscles[0].targets.empty());
        QCOMPARE(forOther.muscles[1].targets.at(0).blendshape, std::string("eyeBlinkRight"));
    }

    void evaluatorMixesAndClamps()
    {
        const FrameAnalysis a = analysisWithLevels(template_);
        const BlendshapeEvaluator defaults(defaultBlendshapeMapping(), template_);
        const std::vector<double> v = defaults.evaluate(a.levels);
        std::map<std::string, double> byName;
        for (std::size_t i = 0; i < v.size(); ++i)
            byName[defaults.names()[i]] = v[i];
        // Image-left muscles drive the actor's right (ARKit "…Right") shapes.
        QCOMPARE(byName.at("eyeBlinkRight"), level(template_, a, "eyelid-left"));
        QCOMPARE(byName.at("mouthSmileLeft"), level(template_, a, "zygomaticus-major-right"));
        QCOMPARE(byName.at("browInnerUp"), level(template_, a, "frontalis-centre"));
        QCOMPARE(byName.at("cheekSquintRight"), 0.5 * level(template_, a, "orbicularis-oculi-left"));
        QCOMPARE(byName.at("browDownLeft"), level(template_, a, "corrugator-supercilii"));

        // Two muscles on one shape add up and clamp at 1; a negative weight clamps at 0.
        BlendshapeMapping m;
        m.muscles = {{"eyelid-left", {{"Blink", 1.0}, {"Wide", -1.0}}}, {"eyelid-right", {{"Blink", 0.9}}}};
        const BlendshapeEvaluator mix(m, template_);
        QCOMPARE(mix.names(), (std::vector<std::string>{"Blink", "Wide"}));
        std::vector<double> levels(template_.muscles.size(), 0.0);
        levels[static_cast<std::size_t>(template_.muscleIndex("eyelid-left"))] = 0.3;
        levels[static_cast<std::size_t>(template_.muscleIndex("eyelid-right"))] = 0.5;
        std::vector<double> out = mix.evaluate(levels);
        QCOMPARE(out[0], 0.3 + 0.9 * 0.5);
        QCOMPARE(out[1], 0.0);
        levels[static_cast<std::size_t>(template_.muscleIndex("eyelid-left"))] = 0.8;
        out = mix.evaluate(levels);
        QCOMPARE(out[0], 1.0);
        QVERIFY(!errorOf([&] { mix.evaluate({0.5}); }).empty());
    }

    void mappingJsonRoundTrip()
    {
        const std::string path = dir_.filePath("mapping.json").toStdString();
        saveBlendshapeMappingFile(path, defaultBlendshapeMapping(), template_.name);
        const BlendshapeMapping back = loadBlendshapeMappingFile(path, template_);
        const BlendshapeMapping original = defaultBlendshapeMapping();
        QCOMPARE(back.muscles.size(), original.muscles.size());
        for (std::size_t i = 0; i < original.muscles.size(); ++i) {
            QCOMPARE(back.muscles[i].muscle, original.muscles[i].muscle); // the file's order is kept
            QCOMPARE(back.muscles[i].targets.size(), original.muscles[i].targets.size());
            for (std::size_t k = 0; k < original.muscles[i].targets.size(); ++k) {
                QCOMPARE(back.muscles[i].targets[k].blendshape, original.muscles[i].targets[k].blendshape);
                QCOMPARE(back.muscles[i].targets[k].weight, original.muscles[i].targets[k].weight);
            }
        }
        // The weight may be left out (1).
        const BlendshapeMapping brief = readBlendshapeMappingJson(
            R"({"format":"coart-blendshape-mapping","version":1,"muscles":{"mentalis":[{"blendshape":"A"}]}})",
            template_);
        QCOMPARE(brief.muscles.at(0).targets.at(0).weight, 1.0);
    }

    void mappingJsonErrors_data()
    {
        QTest::addColumn<QString>("json");
        QTest::addColumn<QString>("reason");
        const QString head = R"({"format":"coart-blendshape-mapping","version":1,"muscles":)";
        QTest::newRow("syntax") << R"({"format": )" << "not valid JSON";
        QTest::newRow("array") << "[1, 2]" << "not a JSON object";
        QTest::newRow("wrong format") << R"({"format":"coart-template","version":1,"muscles":{}})"
                                      << "not a blendshape mapping";
        QTest::newRow("wrong version") << R"({"format":"coart-blendshape-mapping","version":7,"muscles":{}})"
                                       << "unsupported blendshape mapping version";
        QTest::newRow("muscles list") << head + "[]}" << "\"muscles\" must be an object";
        QTest::newRow("unknown muscle") << head + R"({"zygomaticus-minor":[{"blendshape":"A"}]}})"
                                        << "muscle \"zygomaticus-minor\" is not in template \"default\"";
        QTest::newRow("not a list") << head + R"({"mentalis":{"blendshape":"A"}}})"
                                    << "muscle \"mentalis\": must be a list";
        QTest::newRow("entry not object") << head + R"({"mentalis":["A"]}})" << "muscle \"mentalis\" entry 1";
        QTest::newRow("missing name") << head + R"({"mentalis":[{"weight":0.5}]}})" << "missing \"blendshape\"";
        QTest::newRow("name not string") << head + R"({"mentalis":[{"blendshape":3}]}})"
                                         << "\"blendshape\" must be a string";
        QTest::newRow("empty name") << head + R"({"mentalis":[{"blendshape":""}]}})" << "a blendshape name is empty";
        QTest::newRow("weight string") << head + R"({"mentalis":[{"blendshape":"A","weight":"1"}]}})"
                                       << "\"weight\" must be a number";
        QTest::newRow("weight too big") << head + R"({"mentalis":[{"blendshape":"A","weight":2.5}]}})"
                                        << "blendshape \"A\" has weight 2.5";
        QTest::newRow("misspelt key") << head + R"({"mentalis":[{"blendshape":"A","wieght":0.5}]}})"
                                      << "unknown key \"wieght\"";
        QTest::newRow("shape twice") << head + R"({"mentalis":[{"blendshape":"A"},{"blendshape":"A"}]}})"
                                     << "blendshape \"A\" is listed twice";
    }
    void mappingJsonErrors()
    {
        QFETCH(QString, json);
        QFETCH(QString, reason);
        const std::string path = writeFile(QString("bad-%1.json").arg(QTest::currentDataTag()), json.toStdString());
        const QString message = QString::fromStdString(errorOf([&] { loadBlendshapeMappingFile(path, template_); }));
        QVERIFY2(message.startsWith(QString::fromStdString(path) + ": "), qPrintable(message)); // names the file
        QVERIFY2(message.contains(reason), qPrintable(message));
    }

    void vmcFrameReachesReceiver()
    {
        OscReceiver receiver;
        QVERIFY(receiver.valid());
        OscSender sender(template_, optionsTo(receiver, OscScheme::Vmc));
        QCOMPARE(QString::fromStdString(sender.target()), QString("127.0.0.1:%1").arg(receiver.port()));
        const std::vector<std::string> names = sender.blendshapeNames();
        QCOMPARE(names.size(), std::size_t(27)); // the default mapping's distinct ARKit shapes
        QVERIFY(std::find(names.begin(), names.end(), "jawOpen") != names.end()); // driven by jaw-drop
        const FrameAnalysis a = analysisWithLevels(template_);
        sender.send(a, 0, 0.0);
        const auto got = receiver.waitFor(names.size() + 1);
        QCOMPARE(got.size(), names.size() + 1);
        QCOMPARE(receiver.bundles(), 1); // one bundle per frame
        std::map<std::string, float> values;
        for (std::size_t i = 0; i < names.size(); ++i) {
            QCOMPARE(got[i].path, std::string("/VMC/Ext/Blend/Val"));
            QCOMPARE(got[i].types, std::string("sf"));
            QCOMPARE(got[i].bundle, 1);
            QCOMPARE(asString(got[i], 0), names[i]);
            values[names[i]] = asFloat(got[i], 1);
        }
        QCOMPARE(got.back().path, std::string("/VMC/Ext/Blend/Apply")); // after every Val
        QCOMPARE(got.back().types, std::string(""));
        QCOMPARE(got.back().bundle, 1);
        // The values are the mapped muscle levels (as OSC floats).
        QCOMPARE(values.at("eyeBlinkRight"), static_cast<float>(level(template_, a, "eyelid-left")));
        QCOMPARE(values.at("eyeBlinkLeft"), static_cast<float>(level(template_, a, "eyelid-right")));
        QCOMPARE(values.at("mouthSmileRight"), static_cast<float>(level(template_, a, "zygomaticus-major-left")));
        QCOMPARE(values.at("mouthFrownLeft"), static_cast<float>(level(template_, a, "depressor-anguli-oris-right")));
        QCOMPARE(values.at("mouthShrugLower"), static_cast<float>(level(template_, a, "mentalis")));
        QCOMPARE(values.at("noseSneerLeft"), static_cast<float>(level(template_, a, "levator-labii-superioris")));
        QCOMPARE(values.at("mouthUpperUpLeft"),
                 static_cast<float>(0.5 * level(template_, a, "levator-labii-superioris")));
        QCOMPARE(sender.packetsSent(), 1LL);
    }

    // The voice's cue as VRM visemes and jawOpen (issue 25, docs/live-output.md's table), on a real UDP socket: a
    // frame with a cue carries aa ih ou ee oh and jawOpen after the mapped blendshapes (jawOpen the larger of the
    // face's jaw-drop and the cue's), every vowel every frame (zeros included), Apply last; a frame without a cue
    // carries none of them; the coart scheme gets P/mouth.
    void visemesFollowTheCue_data()
    {
        QTest::addColumn<char>("shape");
        QTest::addColumn<QString>("vowel");
        QTest::addColumn<double>("weight");
        QTest::newRow("B") << 'B' << "ih" << 1.0;
        QTest::newRow("C") << 'C' << "ee" << 1.0;
        QTest::newRow("D") << 'D' << "aa" << 1.0;
        QTest::newRow("E") << 'E' << "oh" << 1.0;
        QTest::newRow("F") << 'F' << "ou" << 1.0;
        QTest::newRow("G") << 'G' << "ih" << 0.4;
        QTest::newRow("H") << 'H' << "aa" << 0.5;
        QTest::newRow("A") << 'A' << "" << 0.0;
        QTest::newRow("X") << 'X' << "" << 0.0;
    }
    void visemesFollowTheCue()
    {
        QFETCH(char, shape);
        QFETCH(QString, vowel);
        QFETCH(double, weight);
        OscReceiver receiver;
        QVERIFY(receiver.valid());
        OscSender sender(template_, optionsTo(receiver, OscScheme::Vmc));
        const std::vector<std::string> names = sender.blendshapeNames();
        CurveFrame f;
        f.analysis = analysisWithLevels(template_);
        f.analysis.levels[static_cast<std::size_t>(template_.muscleIndex("jaw-drop"))] = 0.1;
        f.mouthCue = shapeFromLetter(shape);
        sender.send(f);
        // The mapped shapes (jawOpen among them), the five vowels, Apply.
        const auto got = receiver.waitFor(names.size() + 5 + 1);
        QCOMPARE(got.size(), names.size() + 5 + 1);
        QCOMPARE(got.back().path, std::string("/VMC/Ext/Blend/Apply"));
        std::map<std::string, float> values;
        for (std::size_t i = 0; i + 1 < got.size(); ++i) {
            QCOMPARE(got[i].path, std::string("/VMC/Ext/Blend/Val"));
            QVERIFY2(values.emplace(asString(got[i], 0), asFloat(got[i], 1)).second, asString(got[i], 0).c_str());
        }
        for (const char* v : {"aa", "ih", "ou", "ee", "oh"})
            QCOMPARE(values.at(v), v == vowel.toStdString() ? static_cast<float>(weight) : 0.0f);
        const double jaw = std::max(0.1, jawDropOfOpenness(shapeOpenness(shapeFromLetter(shape))));
        QCOMPARE(values.at("jawOpen"), static_cast<float>(jaw));
        // Everything else is the face's, as without a voice.
        QCOMPARE(values.at("mouthSmileRight"), static_cast<float>(level(template_, f.analysis, "zygomaticus-major-left")));

        // Without a cue (the voice off): no vowels, jawOpen the face's.
        OscReceiver silent;
        OscSender plain(template_, optionsTo(silent, OscScheme::Vmc));
        f.mouthCue.reset();
        plain.send(f);
        const auto none = silent.waitFor(names.size() + 1);
        QCOMPARE(none.size(), names.size() + 1);
        for (const OscReceived& m : none)
            if (!m.args.empty()) {
                QVERIFY(asString(m, 0) != "aa" && asString(m, 0) != "oh");
                if (asString(m, 0) == "jawOpen")
                    QCOMPARE(asFloat(m, 1), 0.1f);
            }

        // The coart scheme: P/mouth with the shape's letter, the five vowels and jawOpen.
        OscReceiver raw;
        OscSender coartSender(template_, optionsTo(raw, OscScheme::Coart));
        f.mouthCue = shapeFromLetter(shape);
        coartSender.send(f);
        const std::size_t expected = 1 + template_.muscles.size() + 1 + template_.regions.size() + 1;
        const auto all = raw.waitFor(expected);
        QCOMPARE(all.size(), expected);
        const OscReceived& mouth = all.back();
        QCOMPARE(mouth.path, std::string("/coart/mouth"));
        QCOMPARE(mouth.types, std::string("sffffff"));
        QCOMPARE(asString(mouth, 0), std::string(1, shape));
        const char* vowels[] = {"aa", "ih", "ou", "ee", "oh"};
        for (std::size_t i = 0; i < 5; ++i)
            QCOMPARE(asFloat(mouth, i + 1), vowels[i] == vowel.toStdString() ? static_cast<float>(weight) : 0.0f);
        QCOMPARE(asFloat(mouth, 6), static_cast<float>(jawDropOfOpenness(shapeOpenness(shapeFromLetter(shape)))));
    }

    void vmcFramesSplitIntoSmallBundlesInOrder()
    {
        OscReceiver receiver;
        QVERIFY(receiver.valid());
        OscSenderOptions o = optionsTo(receiver, OscScheme::Vmc);
        o.maxPacketBytes = 256; // about six Vals per datagram
        OscSender sender(template_, o);
        const std::size_t perFrame = sender.blendshapeNames().size() + 1;
        const FrameAnalysis a = analysisWithLevels(template_);
        constexpr int kFrames = 3;
        for (int f = 0; f < kFrames; ++f)
            sender.send(a, f, f / 30.0);
        const auto got = receiver.waitFor(perFrame * kFrames);
        QCOMPARE(got.size(), perFrame * kFrames);
        QVERIFY(sender.packetsSent() > kFrames);
        QCOMPARE(static_cast<long long>(receiver.bundles()), sender.packetsSent());
        for (int f = 0; f < kFrames; ++f) {
            const std::size_t base = perFrame * static_cast<std::size_t>(f);
            for (std::size_t i = 0; i + 1 < perFrame; ++i) {
                QCOMPARE(got[base + i].path, std::string("/VMC/Ext/Blend/Val"));
                QCOMPARE(asString(got[base + i], 0), sender.blendshapeNames()[i]);
                QVERIFY(got[base + i].bundle >= 1);
            }
            QCOMPARE(got[base + perFrame - 1].path, std::string("/VMC/Ext/Blend/Apply"));
            QVERIFY(got[base + perFrame - 1].bundle > got[base].bundle); // the frame spans bundles
        }
    }

    void vmcWithAnEditedMapping()
    {
        OscReceiver receiver;
        QVERIFY(receiver.valid());
        OscSenderOptions o = optionsTo(receiver, OscScheme::Vmc);
        const std::string path = writeFile("vrm.json", R"({"format":"coart-blendshape-mapping","version":1,
            "muscles":{"zygomaticus-major-left":[{"blendshape":"Joy","weight":0.5}],
                       "zygomaticus-major-right":[{"blendshape":"Joy","weight":0.5}]}})");
        o.mapping = loadBlendshapeMappingFile(path, template_);
        OscSender sender(template_, o);
        const FrameAnalysis a = analysisWithLevels(template_);
        sender.send(a, 0, 0);
        const auto got = receiver.waitFor(2);
        QCOMPARE(got.size(), std::size_t(2));
        QCOMPARE(asString(got[0], 0), std::string("Joy"));
        QCOMPARE(asFloat(got[0], 1), static_cast<float>(0.5 * level(template_, a, "zygomaticus-major-left") +
                                                        0.5 * level(template_, a, "zygomaticus-major-right")));
        QCOMPARE(got[1].path, std::string("/VMC/Ext/Blend/Apply"));
    }

    void coartSchemeSendsLevelsAndRegions()
    {
        OscReceiver receiver;
        QVERIFY(receiver.valid());
        OscSenderOptions o = optionsTo(receiver, OscScheme::Coart);
        o.prefix = "/rig/face";
        for (const auto& r : template_.regions) {
            o.entryNames.emplace_back();
            for (int m : r.muscles)
                o.entryNames.back().push_back(template_.muscles[static_cast<std::size_t>(m)].name);
        }
        OscSender sender(template_, o);
        QVERIFY(sender.blendshapeNames().empty());
        FrameAnalysis a = analysisWithLevels(template_);
        a.found = false;
        const int mouthLeft = template_.regionIndex("mouth-left");
        a.regions[static_cast<std::size_t>(mouthLeft)] = {1, 2, 0.75, 0.9, 0.8, 1.0}; // entry 1: buccinator-left
        sender.send(a, 41, 1.5);

        const std::size_t muscles = template_.muscles.size(), regions = template_.regions.size();
        const auto got = receiver.waitFor(1 + muscles + 1 + regions);
        QCOMPARE(got.size(), 1 + muscles + 1 + regions);
        QCOMPARE(got[0].path, std::string("/rig/face/frame"));
        QCOMPARE(got[0].types, std::string("ifi"));
        QCOMPARE(asInt(got[0], 0), 41);
        QCOMPARE(asFloat(got[0], 1), 1.5f);
        QCOMPARE(asInt(got[0], 2), 0); // not found
        for (std::size_t m = 0; m < muscles; ++m) {
            const OscReceived& msg = got[1 + m];
            QCOMPARE(msg.path, "/rig/face/muscle/" + template_.muscles[m].name);
            QCOMPARE(msg.types, std::string("f"));
            QCOMPARE(asFloat(msg, 0), static_cast<float>(a.levels[m]));
        }
        const OscReceived& vector = got[1 + muscles];
        QCOMPARE(vector.path, std::string("/rig/face/muscles"));
        QCOMPARE(vector.types, std::string(muscles, 'f'));
        for (std::size_t m = 0; m < muscles; ++m)
            QCOMPARE(asFloat(vector, m), static_cast<float>(a.levels[m]));
        for (std::size_t r = 0; r < regions; ++r) {
            const OscReceived& msg = got[2 + muscles + r];
            QCOMPARE(msg.path, "/rig/face/region/" + template_.regions[r].name);
            QCOMPARE(msg.types, std::string("siff"));
            if (static_cast<int>(r) == mouthLeft) {
                QCOMPARE(asString(msg, 0), std::string("buccinator-left"));
                QCOMPARE(asInt(msg, 1), 2);
                QCOMPARE(asFloat(msg, 2), 0.75f);
                QCOMPARE(asFloat(msg, 3), 0.8f);
            } else {
                QCOMPARE(asString(msg, 0), std::string("neutral"));
                QCOMPARE(asInt(msg, 1), -1);
            }
        }
        // 1 + 16 + 1 + 9 messages, about 1,450 bytes: two datagrams under the 1,400-byte limit, one with more room.
        QCOMPARE(sender.packetsSent(), 2LL);
        QCOMPARE(receiver.bundles(), 2);
        o.maxPacketBytes = 4000;
        OscSender roomy(template_, o);
        roomy.send(a, 42, 1.6);
        QCOMPARE(receiver.waitFor(2 * got.size()).size(), 2 * got.size());
        QCOMPARE(roomy.packetsSent(), 1LL);
    }

    void senderRejectsBadOptions()
    {
        OscSenderOptions o;
        o.endpoint = {"no-such-host.invalid", 9000};
        QString message = QString::fromStdString(errorOf([&] { OscSender(template_, o); }));
        QVERIFY2(message.contains("cannot resolve host \"no-such-host.invalid\""), qPrintable(message));
        QVERIFY2(message.contains("OSC address \"no-such-host.invalid:9000\""), qPrintable(message));

        o.endpoint = {"127.0.0.1", 9000};
        o.scheme = OscScheme::Coart;
        for (const char* bad : {"coart", "/coart/", "/co art", "/", "/a//b", "/a*"}) {
            o.prefix = bad;
            message = QString::fromStdString(errorOf([&] { OscSender(template_, o); }));
            QVERIFY2(message.contains(QString("OSC prefix \"%1\"").arg(bad)), qPrintable(message));
        }
        o.prefix = "/coart";
        FaceTemplate spaced = template_;
        spaced.muscles[0].name = "frontalis left";
        message = QString::fromStdString(errorOf([&] { OscSender(spaced, o); }));
        QVERIFY2(message.contains("muscle \"frontalis left\" cannot be part of an OSC address"), qPrintable(message));

        o.scheme = OscScheme::Vmc;
        o.mapping.muscles = {{"risorius", {{"A", 1.0}}}};
        o.mappingSource = "rig.json";
        message = QString::fromStdString(errorOf([&] { OscSender(template_, o); }));
        QVERIFY2(message.contains("rig.json: muscle \"risorius\" is not in template"), qPrintable(message));

        QVERIFY(!errorOf([] { oscSchemeFromName("osc"); }).empty());
        QCOMPARE(oscSchemeFromName(oscSchemeName(OscScheme::Coart)), OscScheme::Coart);

        const OscSenderOptions defaults;
        OscSender sender(template_, defaults);
        FrameAnalysis shortFrame;
        shortFrame.levels = {0.5, 0.5};
        message = QString::fromStdString(errorOf([&] { sender.send(shortFrame, 3, 0.1); }));
        QVERIFY2(message.contains("frame 3 has 2 muscle levels"), qPrintable(message));
    }

    void refusedDatagramFails()
    {
        OscReceiver receiver;
        QVERIFY(receiver.valid());
        // A blendshape name beyond UDP's 65,507-byte limit: the kernel refuses the datagram (EMSGSIZE), and the
        // refusal surfaces as an error naming the address and the frame.
        OscSenderOptions o = optionsTo(receiver, OscScheme::Vmc);
        o.mapping.muscles = {{"mentalis", {{std::string(70000, 'x'), 1.0}}}};
        OscSender sender(template_, o);
        const QString message =
            QString::fromStdString(errorOf([&] { sender.send(analysisWithLevels(template_), 7, 0); }));
        QVERIFY2(message.contains(QString("OSC to 127.0.0.1:%1: cannot send frame 7").arg(receiver.port())),
                 qPrintable(message));
        QCOMPARE(sender.packetsSent(), 0LL);
        // IPv6 is refused up front (Debian's liblo has no IPv6).
        o.endpoint = {"::1", 39539};
        QVERIFY(QString::fromStdString(errorOf([&] { OscSender(template_, o); })).contains("IPv6 is not supported"));
    }

    void pacerNeverRunsAhead()
    {
        FramePacer pacer;
        const auto start = std::chrono::steady_clock::now();
        pacer.waitUntil(2.0); // the first frame starts the clock, whatever its time stamp
        pacer.waitUntil(2.02);
        pacer.waitUntil(2.05);
        const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        QVERIFY2(elapsed >= 0.05, qPrintable(QString::number(elapsed))); // a lower bound: sleep_until's promise
    }
};

QTEST_GUILESS_MAIN(TestLive)
#include "test_live.moc"
