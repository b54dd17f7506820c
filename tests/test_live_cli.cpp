// `coart analyze --osc` and `coart osc-mapping` as a user runs them (issue 8): a small synthetic actor is trained
// through the CLI, a one-second performance is analysed live, and an in-test liblo receiver counts what arrives;
// with --lipsync, each frame also carries the voice's VRM visemes (issue 25).
#include "tests/support/CoartProcess.h"
#include "tests/support/OscReceiver.h"

#include <QFile>
#include <QProcess>
#include <QRegularExpression>
#include <QTemporaryDir>
#include <QtTest>

#include <algorithm>
#include <map>

namespace {

using coart::test::OscReceived;
using coart::test::OscReceiver;
using Run = coart::test::CliRun;

Run runCli(const QStringList& args) { return coart::test::runCoart(args); }

std::size_t countPath(const std::vector<OscReceived>& got, const std::string& path)
{
    return static_cast<std::size_t>(
        std::count_if(got.begin(), got.end(), [&](const OscReceived& m) { return m.path == path; }));
}

// "…: 30 frames (face found in 30) …" → 30
int framesReported(const QByteArray& out)
{
    const auto match = QRegularExpression(R"(: (\d+) frames \(face found)").match(QString::fromUtf8(out));
    return match.hasMatch() ? match.captured(1).toInt() : -1;
}

} // namespace

class TestLiveCli : public QObject {
    Q_OBJECT
private:
    QTemporaryDir dir_;
    QString path(const QString& name) const { return dir_.filePath(name); }
    static constexpr int kFrames = 30; // one second at 30 fps

    // analyze PROJECT INPUT --actor ann, plus `extra`.
    QStringList analyze(const QStringList& extra) const
    {
        return QStringList{"analyze", path("p.coart"), path("perf/performance.mkv"), "--actor", "ann"} + extra;
    }

private slots:
    void initTestCase()
    {
        QVERIFY(dir_.isValid());
        const QByteArray error = coart::test::makeSmallTrainedActor(dir_.path(), 1);
        QVERIFY2(error.isEmpty(), error.constData());
    }

    void vmcOneApplyPerFrame()
    {
        OscReceiver receiver;
        QVERIFY(receiver.valid());
        const Run run = runCli(analyze({"--osc", QString("127.0.0.1:%1").arg(receiver.port())}));
        QVERIFY2(run.code == 0, run.err.constData());
        QCOMPARE(framesReported(run.out), kFrames);
        QVERIFY2(run.out.contains("OSC vmc 127.0.0.1:"), run.out.constData());
        const std::size_t perFrame = 27 + 1; // the default mapping's blendshapes + Apply
        const auto got = receiver.waitFor(perFrame * kFrames);
        QCOMPARE(countPath(got, "/VMC/Ext/Blend/Apply"), std::size_t(kFrames));
        QCOMPARE(countPath(got, "/VMC/Ext/Blend/Val"), std::size_t(27 * kFrames));
        QCOMPARE(receiver.bundles(), kFrames); // one bundle per frame
        for (const OscReceived& m : got)
            if (m.path == "/VMC/Ext/Blend/Val") {
                const float v = std::get<float>(m.args.at(1));
                QVERIFY(v >= 0.0f && v <= 1.0f);
            }
    }

    void coartSchemeWithPrefixCurvesAndRealtime()
    {
        OscReceiver receiver;
        QVERIFY(receiver.valid());
        const Run run = runCli(analyze({"--osc", QString("127.0.0.1:%1").arg(receiver.port()), "--osc-scheme",
                                        "coart", "--osc-prefix", "/actor/ann", "--realtime", "--out",
                                        path("curves.csv")}));
        QVERIFY2(run.code == 0, run.err.constData());
        const std::size_t perFrame = 1 + 19 + 1 + 9; // frame, the default template's muscles, vector, regions
        const auto got = receiver.waitFor(perFrame * kFrames);
        QCOMPARE(countPath(got, "/actor/ann/frame"), std::size_t(kFrames));
        QCOMPARE(countPath(got, "/actor/ann/muscle/mentalis"), std::size_t(kFrames));
        int expected = 0;
        for (const OscReceived& m : got)
            if (m.path == "/actor/ann/frame")
                QCOMPARE(std::get<int>(m.args.at(0)), expected++); // in order
        // The curves file was written as well, and its levels are the ones sent.
        QFile csv(path("curves.csv"));
        QVERIFY(csv.open(QIODevice::ReadOnly));
        const QList<QByteArray> lines = csv.readAll().trimmed().split('\n');
        QCOMPARE(lines.size(), 1 + kFrames);
        const int column = lines[0].split(',').indexOf("mentalis");
        QVERIFY(column > 0);
        std::vector<float> sent;
        for (const OscReceived& m : got)
            if (m.path == "/actor/ann/muscle/mentalis")
                sent.push_back(std::get<float>(m.args.at(0)));
        for (int f = 0; f < kFrames; ++f) // the CSV has 5 decimals
            QVERIFY(std::abs(lines[1 + f].split(',')[column].toDouble() - sent[static_cast<std::size_t>(f)]) < 1e-5);
    }

    // `--lipsync --audio` with `--osc` (no --out needed): every frame's bundle carries aa ih ou ee oh and jawOpen,
    // and the vowels are the table's for the frame's cue (docs/live-output.md), which the curves file names.
    void lipsyncSendsVisemes()
    {
        QProcess espeak;
        espeak.start("espeak-ng", {"-w", path("say.wav"), "Wide open jaw, and a puckered ooh."});
        QVERIFY2(espeak.waitForFinished(30000) && espeak.exitCode() == 0, "espeak-ng (Debian package espeak-ng)");
        OscReceiver receiver;
        QVERIFY(receiver.valid());
        const QString to = QString("127.0.0.1:%1").arg(receiver.port());
        Run run = runCli(analyze({"--lipsync", "--audio", path("say.wav"), "--osc", to}));
        QVERIFY2(run.code == 0, run.err.constData());
        run = runCli(analyze({"--lipsync", "--audio", path("say.wav"), "--out", path("voiced.csv")}));
        QVERIFY2(run.code == 0, run.err.constData());
        QFile csv(path("voiced.csv"));
        QVERIFY(csv.open(QIODevice::ReadOnly));
        const QList<QByteArray> lines = csv.readAll().trimmed().split('\n');
        QCOMPARE(lines.size(), 1 + kFrames);
        const int cueColumn = lines[0].split(',').indexOf("mouth_cue");
        QVERIFY(cueColumn > 0);
        const std::size_t perFrame = 27 + 5 + 1; // the mapped blendshapes (jawOpen among them), the vowels, Apply
        const auto got = receiver.waitFor(perFrame * kFrames);
        QCOMPARE(countPath(got, "/VMC/Ext/Blend/Apply"), std::size_t(kFrames));
        const std::map<char, std::pair<std::string, float>> table{{'B', {"ih", 1.0f}}, {'C', {"ee", 1.0f}},
                                                                  {'D', {"aa", 1.0f}}, {'E', {"oh", 1.0f}},
                                                                  {'F', {"ou", 1.0f}}, {'G', {"ih", 0.4f}},
                                                                  {'H', {"aa", 0.5f}}};
        int frame = 0, speaking = 0;
        std::map<std::string, float> values;
        for (const OscReceived& m : got) {
            if (m.path == "/VMC/Ext/Blend/Val") {
                values[std::get<std::string>(m.args.at(0))] = std::get<float>(m.args.at(1));
                continue;
            }
            QCOMPARE(m.path, std::string("/VMC/Ext/Blend/Apply"));
            const QByteArray cue = lines[1 + frame].split(',')[cueColumn];
            QCOMPARE(cue.size(), 1);
            const auto vowel = table.find(cue[0]);
            for (const char* v : {"aa", "ih", "ou", "ee", "oh"}) {
                QVERIFY2(values.count(v), v);
                const float expected = vowel != table.end() && vowel->second.first == v ? vowel->second.second : 0.0f;
                QVERIFY2(values.at(v) == expected, qPrintable(QString("frame %1, cue %2: %3 = %4")
                                                                 .arg(frame).arg(cue[0]).arg(v).arg(values.at(v))));
            }
            speaking += vowel != table.end();
            values.clear();
            ++frame;
        }
        QCOMPARE(frame, kFrames);
        QVERIFY(speaking >= 5);
    }

    void editedMappingDrivesOtherBlendshapes()
    {
        const Run dump = runCli({"osc-mapping", "--out", path("mapping.json")});
        QVERIFY2(dump.code == 0, dump.err.constData());
        QFile file(path("mapping.json"));
        QVERIFY(file.open(QIODevice::ReadOnly));
        QByteArray json = file.readAll();
        file.close();
        QVERIFY(json.contains("\"eyeBlinkRight\""));
        QCOMPARE(runCli({"osc-mapping", "--check", path("mapping.json")}).code, 0);
        // A VRM 0.x rig: blinks by Blink_L/Blink_R.
        json.replace("\"eyeBlinkRight\"", "\"Blink_R\"").replace("\"eyeBlinkLeft\"", "\"Blink_L\"");
        QVERIFY(file.open(QIODevice::WriteOnly | QIODevice::Truncate));
        file.write(json);
        file.close();

        OscReceiver receiver;
        QVERIFY(receiver.valid());
        const Run run = runCli(analyze({"--osc", QString("127.0.0.1:%1").arg(receiver.port()), "--osc-mapping",
                                        path("mapping.json")}));
        QVERIFY2(run.code == 0, run.err.constData());
        const auto got = receiver.waitFor(25 * kFrames);
        QCOMPARE(countPath(got, "/VMC/Ext/Blend/Apply"), std::size_t(kFrames));
        std::size_t blinkR = 0, eyeBlink = 0;
        for (const OscReceived& m : got)
            if (m.path == "/VMC/Ext/Blend/Val") {
                const auto name = std::get<std::string>(m.args.at(0));
                blinkR += name == "Blink_R";
                eyeBlink += name.rfind("eyeBlink", 0) == 0;
            }
        QCOMPARE(blinkR, std::size_t(kFrames));
        QCOMPARE(eyeBlink, std::size_t(0));
    }

    void badOptionsFailWithOneLine_data()
    {
        QTest::addColumn<QStringList>("extra");
        QTest::addColumn<QString>("reason");
        QTest::newRow("no output") << QStringList{} << "give --out FILE, --osc HOST:PORT or both";
        QTest::newRow("no port") << QStringList{"--osc", "localhost"}
                                 << "OSC address \"localhost\": expected HOST:PORT";
        QTest::newRow("bad port") << QStringList{"--osc", "localhost:70000"} << "outside 1..65535";
        QTest::newRow("bad host") << QStringList{"--osc", "no-such-host.invalid:9000"} << "cannot resolve host";
        QTest::newRow("bad prefix") << QStringList{"--osc", "127.0.0.1:9", "--osc-scheme", "coart", "--osc-prefix",
                                                   "coart"}
                                    << "OSC prefix \"coart\"";
        QTest::newRow("missing mapping") << QStringList{"--osc", "127.0.0.1:9", "--osc-mapping", "/nonexistent.json"}
                                         << "/nonexistent.json: cannot open blendshape mapping";
    }
    void badOptionsFailWithOneLine()
    {
        QFETCH(QStringList, extra);
        QFETCH(QString, reason);
        const Run run = runCli(analyze(extra));
        QCOMPARE(run.code, 1);
        QVERIFY2(run.err.contains(reason.toUtf8()), run.err.constData());
        QVERIFY2(run.err.startsWith("coart analyze: "), run.err.constData());
        QCOMPARE(run.err.trimmed().count('\n'), 0);
    }

    void badMappingNamesFileAndEntry()
    {
        QFile file(path("bad-mapping.json"));
        QVERIFY(file.open(QIODevice::WriteOnly));
        file.write(R"({"format":"coart-blendshape-mapping","version":1,"muscles":{"jaw":[{"blendshape":"jawOpen"}]}})");
        file.close();
        for (const QStringList& args :
             {analyze({"--osc", "127.0.0.1:9", "--osc-mapping", path("bad-mapping.json")}),
              QStringList{"osc-mapping", "--check", path("bad-mapping.json")}}) {
            const Run run = runCli(args);
            QCOMPARE(run.code, 1);
            QVERIFY2(run.err.contains((path("bad-mapping.json") + ": muscle \"jaw\" is not in template").toUtf8()),
                     run.err.constData());
        }
    }
};

QTEST_GUILESS_MAIN(TestLiveCli)
#include "test_live_cli.moc"
