// The actor workflow through the command line, as a user runs it: synthesise a session, train, analyse,
// evaluate — with bounded accuracy — and the bad inputs that must leave the project as it was.
#include "tests/support/CoartProcess.h"
#include <QDir>
#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QTemporaryDir>
#include <QImage>
#include <QtTest>

#include <algorithm>
#include <cmath>

namespace {

using Run = coart::test::CliRun;

Run runCli(const QStringList& args) { return coart::test::runCoart(args); }

QJsonObject info(const QString& project)
{
    return QJsonDocument::fromJson(runCli({"info", project, "--json"}).out).object();
}

// A CSV of numbers with a header row (truth.csv, curves.csv): column by name, value by row.
struct Table {
    QList<QByteArray> header;
    std::vector<std::vector<double>> rows;
    int column(const char* name) const { return static_cast<int>(header.indexOf(name)); }
    double at(std::size_t row, const char* name) const { return rows[row][static_cast<std::size_t>(column(name))]; }
};

Table readTable(const QString& file)
{
    QFile f(file);
    if (!f.open(QIODevice::ReadOnly))
        qFatal("cannot read %s", qPrintable(file));
    const QList<QByteArray> lines = f.readAll().trimmed().split('\n');
    Table t{lines[0].split(','), {}};
    for (qsizetype i = 1; i < lines.size(); ++i) {
        std::vector<double> row;
        for (const QByteArray& v : lines[i].split(','))
            row.push_back(v.toDouble());
        t.rows.push_back(row);
    }
    return t;
}

// The session's manifest without the clips of the gestures beyond the paper (mouth-open): what a session of the
// 16-muscle template recorded.
void writePaperManifest(const QString& from, const QString& to)
{
    QFile in(from);
    if (!in.open(QIODevice::ReadOnly))
        qFatal("cannot read %s", qPrintable(from));
    QJsonObject m = QJsonDocument::fromJson(in.readAll()).object();
    QJsonArray clips;
    for (const auto& c : m["clips"].toArray())
        if (c.toObject()["gesture"].toString() != "mouth-open")
            clips.append(c);
    m["clips"] = clips;
    QFile out(to);
    if (!out.open(QIODevice::WriteOnly) || out.write(QJsonDocument(m).toJson()) < 0)
        qFatal("cannot write %s", qPrintable(to));
}

const std::vector<const char*> kSmile = {"zygomaticus-major-left", "zygomaticus-major-right"};
const std::vector<const char*> kMouthCorners = {"zygomaticus-major-left",     "zygomaticus-major-right",
                                                "buccinator-left",            "buccinator-right",
                                                "depressor-anguli-oris-left", "depressor-anguli-oris-right"};
const std::vector<const char*> kLipsApart = {"lips-apart-left", "lips-apart-right"};

// Over the frames where the performer talks and the mouth's corners do nothing else (the jaw's truth at least 0.2,
// the six corner muscles' under 0.05): the mean over frames of the largest level of `table` among `muscles`, and
// the number of such frames.
std::pair<double, int> whileTalking(const Table& truth, const Table& table, const std::vector<const char*>& muscles)
{
    double sum = 0;
    int n = 0;
    for (std::size_t f = 0; f < truth.rows.size(); ++f) {
        bool quietCorners = truth.at(f, "jaw-drop") >= 0.2;
        for (const char* m : kMouthCorners)
            quietCorners = quietCorners && truth.at(f, m) < 0.05;
        if (!quietCorners)
            continue;
        double largest = 0;
        for (const char* m : muscles)
            largest = std::max(largest, table.at(f, m));
        sum += largest;
        ++n;
    }
    return {n ? sum / n : 0.0, n};
}

} // namespace

class TestWorkflow : public QObject {
    Q_OBJECT
private:
    QTemporaryDir dir_;
    QString path(const QString& name) const { return dir_.filePath(name); }
    Run train_;   ///< `coart train --json` of actor "ann" (markers), run once for every slot
    Run analyze_; ///< `coart analyze` of the performance with "ann" into curves.csv

    // Every blink of the performance (both lids at least 80 % closed in the truth) is seen on both eyes at its
    // most-closed frame, near the true level. Measured on this 6 s performance: 2 blinks, both on both eyes, level
    // error at closure 0.01–0.13 (eyelid-left 0.92 / 0.92, eyelid-right 0.92 / 0.80 against truth 1.00 / 0.93).
    void blinksReachBothEyes(const QList<QByteArray>& curves)
    {
        QFile truthFile(path("perf/truth.csv"));
        QVERIFY(truthFile.open(QIODevice::ReadOnly));
        const QList<QByteArray> truth = truthFile.readAll().trimmed().split('\n');
        const auto column = [](const QList<QByteArray>& table, const char* name) {
            return static_cast<int>(table[0].split(',').indexOf(name));
        };
        const int tl = column(truth, "eyelid-left"), tr = column(truth, "eyelid-right");
        const int cl = column(curves, "eyelid-left"), cr = column(curves, "eyelid-right");
        QVERIFY(tl > 0 && tr > 0 && cl > 0 && cr > 0);
        QCOMPARE(truth.size(), curves.size());
        const auto at = [](const QList<QByteArray>& table, int row, int col) { return table[row].split(',')[col].toDouble(); };
        int blinks = 0;
        for (int row = 2; row + 1 < truth.size(); ++row) {
            const double closed = std::min(at(truth, row, tl), at(truth, row, tr));
            // The most-closed frame of a blink: a local maximum of both lids' truth above 0.8.
            if (!(closed > 0.8 && closed >= std::min(at(truth, row - 1, tl), at(truth, row - 1, tr)) &&
                  closed > std::min(at(truth, row + 1, tl), at(truth, row + 1, tr))))
                continue;
            ++blinks;
            for (const auto& [t, c] : {std::pair{tl, cl}, std::pair{tr, cr}}) {
                const double error = std::abs(at(curves, row, c) - at(truth, row, t));
                QVERIFY2(error < 0.25, qPrintable(QString("blink at frame %1: lid level %2, truth %3")
                                                     .arg(row - 1).arg(at(curves, row, c)).arg(at(truth, row, t))));
            }
        }
        QVERIFY(blinks >= 2);
    }

private slots:
    void initTestCase()
    {
        QVERIFY(dir_.isValid());
        QCOMPARE(runCli({"synth", "session", "--identity", "3", "--seed", "1", "--markers", "--out", path("session")}).code, 0);
        QCOMPARE(runCli({"synth", "performance", "--identity", "3", "--seed", "2", "--seconds", "6", "--markers", "--out",
                        path("perf")}).code, 0);
        QCOMPARE(runCli({"new", path("p.coart")}).code, 0);
        // Every slot uses actor "ann" and its curves: trained and analysed here, so each slot runs alone.
        train_ = runCli({"train", path("p.coart"), "--actor", "ann", "--session", path("session/manifest.json"), "--json",
                         "--folds", "3"});
        QVERIFY2(train_.code == 0, train_.err.constData());
        analyze_ = runCli({"analyze", path("p.coart"), path("perf/performance.mkv"), "--actor", "ann", "--out",
                           path("curves.csv")});
        QVERIFY2(analyze_.code == 0, analyze_.err.constData());
    }

    void trainAnalyseEvaluate()
    {
        const Run& train = train_;
        const QJsonObject report = QJsonDocument::fromJson(train.out).object();
        QCOMPARE(report["regions"].toArray().size(), 9);
        QVERIFY(report["summary"].toObject().contains("cross_validation"));
        // The markers aligner found the face in every frame of every clip.
        for (const auto& c : report["clips"].toArray())
            QCOMPARE(c.toObject()["found"].toInt(), c.toObject()["frames"].toInt());
        const QJsonObject stored = info(path("p.coart"));
        QCOMPARE(stored["models"].toInt(), 1);
        QCOMPARE(stored["clips"].toInt(), 11); // the session's media went into the project: neutral + 10 gestures
        // The settings analysis repeats, as stored: markers found from the manifest, their transform unfiltered.
        const QJsonObject trained = stored["trained_models"].toArray().at(0).toObject();
        QCOMPARE(trained["actor"].toString(), QString("ann"));
        const QJsonObject n = trained["normalisation"].toObject();
        QCOMPARE(n["aligner"].toString(), QString("markers"));
        QCOMPARE(n["transform_smoothing"].toString(), QString("none"));
        QCOMPARE(n["lighting"].toString(), QString("dog"));

        QFile csv(path("curves.csv"));
        QVERIFY(csv.open(QIODevice::ReadOnly));
        const QList<QByteArray> lines = csv.readAll().trimmed().split('\n');
        QCOMPARE(lines.size(), 1 + 180);
        QVERIFY(lines[0].startsWith("frame,time,found,frontalis-left,"));
        blinksReachBothEyes(lines);

        const Run eval = runCli({"eval", path("p.coart"), path("perf/performance.mkv"), "--actor", "ann", "--truth",
                                path("perf/truth.csv")});
        QVERIFY2(eval.code == 0, eval.err.constData());
        const QJsonObject m = QJsonDocument::fromJson(eval.out).object();
        qInfo("single: actuation MAE %.3f, active muscle %.3f, neutral %.3f, %.0f fps", m["actuation_mae"].toDouble(),
              m["active_muscle_accuracy"].toDouble(), m["neutral_accuracy"].toDouble(), m["fps"].toDouble());
        QCOMPARE(m["frames"].toInt(), 180);
        // The targets of issue 6 (measured here 0.016 / 0.923 / 0.996, 0.018 / 0.922 / 0.996 before the jaw's three
        // muscles joined the mean; the README's "Accuracy" has the rest).
        QVERIFY(m["actuation_mae"].toDouble() <= 0.08);
        QVERIFY(m["active_muscle_accuracy"].toDouble() >= 0.90);
        QVERIFY(m["neutral_accuracy"].toDouble() >= 0.95);
        QVERIFY(m["per_muscle_mae"].toObject().contains("mentalis"));
        QVERIFY(m["per_region"].toObject().contains("mouth-left"));

        // The paper's max-cosine level rule, for comparison: same muscles, coarser levels.
        const Run cosine = runCli({"eval", path("p.coart"), path("perf/performance.mkv"), "--actor", "ann", "--truth",
                                  path("perf/truth.csv"), "--level", "cosine"});
        QVERIFY2(cosine.code == 0, cosine.err.constData());
        const QJsonObject c = QJsonDocument::fromJson(cosine.out).object();
        qInfo("cosine levels: actuation MAE %.3f, active muscle %.3f", c["actuation_mae"].toDouble(),
              c["active_muscle_accuracy"].toDouble());
        QCOMPARE(c["level"].toString(), QString("cosine"));
        QCOMPARE(m["level"].toString(), QString("nearest"));
        QVERIFY(m["actuation_mae"].toDouble() < c["actuation_mae"].toDouble());

        const Run sep = runCli({"eval", path("p.coart"), path("perf/performance.mkv"), "--actor", "ann", "--truth",
                               path("perf/truth.csv"), "--mode", "separate"});
        QVERIFY2(sep.code == 0, sep.err.constData());
        const QJsonObject s = QJsonDocument::fromJson(sep.out).object();
        qInfo("separate: actuation MAE %.3f, active muscle %.3f, neutral %.3f", s["actuation_mae"].toDouble(),
              s["active_muscle_accuracy"].toDouble(), s["neutral_accuracy"].toDouble());
        QCOMPARE(s["mode"].toString(), QString("separate"));
        QCOMPARE(s["frames"].toInt(), 180);
        // Measured 0.019 / 0.924 / 0.996 (single: 0.018 / 0.922 / 0.996): separation changes little on a
        // performance of one muscle group at a time, and must not cost accuracy.
        QVERIFY(s["actuation_mae"].toDouble() <= 0.03);
        QVERIFY(s["active_muscle_accuracy"].toDouble() >= 0.90);
        QVERIFY(s["neutral_accuracy"].toDouble() >= 0.98);
    }

    void markerlessTrainingRegistersOntoTheNeutralFace()
    {
        // Without the head frame: dlib's landmarks, every frame registered onto the session's mean neutral face
        // (the default for landmarks). Measured here 0.024 / 0.923 / 0.942 (0.030 / 0.975 / 0.952 before the jaw); on
        // the README's 10 s performance
        // 0.024 / 0.973 / 0.992, and without the registration (--refine none) active-muscle accuracy is 0.35 there.
        const Run train = runCli({"train", path("p.coart"), "--actor", "lee", "--session", path("session/manifest.json"),
                                  "--aligner", "landmarks", "--folds", "0"});
        QVERIFY2(train.code == 0, train.err.constData());
        QJsonObject lee;
        for (const auto& m : info(path("p.coart"))["trained_models"].toArray())
            if (m.toObject()["actor"].toString() == "lee")
                lee = m.toObject()["normalisation"].toObject();
        QCOMPARE(lee["aligner"].toString(), QString("landmarks"));
        QCOMPARE(lee["neutral_reference"].toBool(), true);
        QCOMPARE(lee["transform_smoothing"].toString(), QString("none"));
        const Run eval = runCli({"eval", path("p.coart"), path("perf/performance.mkv"), "--actor", "lee", "--truth",
                                path("perf/truth.csv")});
        QVERIFY2(eval.code == 0, eval.err.constData());
        const QJsonObject m = QJsonDocument::fromJson(eval.out).object();
        qInfo("landmarks, registered: actuation MAE %.3f, active muscle %.3f, neutral %.3f, %.0f fps",
              m["actuation_mae"].toDouble(), m["active_muscle_accuracy"].toDouble(), m["neutral_accuracy"].toDouble(),
              m["fps"].toDouble());
        QCOMPARE(m["found"].toInt(), 180);
        QVERIFY(m["actuation_mae"].toDouble() <= 0.08);
        QVERIFY(m["active_muscle_accuracy"].toDouble() >= 0.90);
        QVERIFY(m["neutral_accuracy"].toDouble() >= 0.93); // a regression bound under the 0.942 measured here
    }

    void renderDrivenByTheActor()
    {
        const QString pip = qEnvironmentVariable("COART_SOURCE_DIR") + "/characters/pip";
        QCOMPARE(runCli({"character", "import", path("p.coart"), pip}).code, 0);
        const Run r = runCli({"render", path("p.coart"), "--character", "pip", "--actor", "ann", path("perf/performance.mkv"),
                              "--side-by-side", "--size", "120x120", "--out", path("frames")});
        QVERIFY2(r.code == 0, r.err.constData());
        const QStringList pngs = QDir(path("frames")).entryList({"*.png"}, QDir::Files, QDir::Name);
        QCOMPARE(pngs.size(), 180);
        // Input (360x240 scaled to 180x120) beside the 120x120 character.
        const QImage first(path("frames/") + pngs.first());
        QCOMPARE(first.size(), QSize(180 + 120, 120));
        // Curves alone have no input frames to show beside the character.
        const Run noFrames = runCli({"render", path("p.coart"), "--character", "pip", "--curves", path("curves.csv"),
                                     "--side-by-side", "--out", path("x.mp4")});
        QCOMPARE(noFrames.code, 1);
        QVERIFY2(noFrames.err.startsWith("coart render: --side-by-side needs --actor"), noFrames.err.constData());
        QVERIFY(!QFile::exists(path("x.mp4")));
    }

    void talkingIsNotASmile()
    {
        // The performer talks (jaw and lips, syllable by syllable) through a performance with the usual expressions.
        QCOMPARE(runCli({"synth", "performance", "--identity", "3", "--seed", "8", "--seconds", "10", "--markers", "--talk",
                        "--out", path("talk")}).code, 0);
        const Run a = runCli({"analyze", path("p.coart"), path("talk/performance.mkv"), "--actor", "ann", "--out",
                              path("talk.csv")});
        QVERIFY2(a.code == 0, a.err.constData());
        const Table truth = readTable(path("talk/truth.csv")), curves = readTable(path("talk.csv"));
        QCOMPARE(curves.rows.size(), truth.rows.size());
        QVERIFY(curves.column("jaw-drop") > 0 && curves.column("lips-apart-left") > 0);

        // The same actor trained with the paper's template (no jaw: the 16-muscle template, the session without its
        // mouth-open clip) reads the speech as something else.
        const Run created = runCli({"new", path("paper.coart"), "--template",
                                    qEnvironmentVariable("COART_SOURCE_DIR") + "/tests/data/template-16.json"});
        QVERIFY2(created.code == 0 && created.out.contains("(16 muscles, 9 gestures, 9 regions)"), created.out.constData());
        writePaperManifest(path("session/manifest.json"), path("session/manifest-16.json"));
        const Run t16 = runCli({"train", path("paper.coart"), "--actor", "ann", "--session", path("session/manifest-16.json"),
                                "--folds", "0"});
        QVERIFY2(t16.code == 0, t16.err.constData());
        const Run a16 = runCli({"analyze", path("paper.coart"), path("talk/performance.mkv"), "--actor", "ann", "--out",
                                path("talk-16.csv")});
        QVERIFY2(a16.code == 0, a16.err.constData());
        const Table curves16 = readTable(path("talk-16.csv"));
        QCOMPARE(curves16.column("jaw-drop"), -1);

        const auto [smile, frames] = whileTalking(truth, curves, kSmile);
        const double smile16 = whileTalking(truth, curves16, kSmile).first;
        const double corners = whileTalking(truth, curves, kMouthCorners).first;
        const double corners16 = whileTalking(truth, curves16, kMouthCorners).first;
        const double jaw = whileTalking(truth, curves, {"jaw-drop"}).first;
        const double jawTruth = whileTalking(truth, truth, {"jaw-drop"}).first;
        const double lips = whileTalking(truth, curves, kLipsApart).first;
        const double lipsTruth = whileTalking(truth, truth, kLipsApart).first;
        qInfo("talking, mouth corners otherwise still, %d frames: mean smile %.3f with the jaw, %.3f without; any corner "
              "muscle %.3f with, %.3f without; jaw-drop %.3f (truth %.3f), lips-apart %.3f (truth %.3f)", frames, smile,
              smile16, corners, corners16, jaw, jawTruth, lips, lipsTruth);
        QVERIFY(frames >= 40);
        // Measured (identity 3, seed 8, 10 s, 63 such frames): mean smile 0.000 with the jaw (0.001 without it); the
        // paper's template reads the speech as the mouth-corner depressors instead, any corner muscle 0.447 against
        // 0.000 with the jaw; jaw-drop 0.301 against a true 0.391, lips-apart 0.459 against 0.432.
        QVERIFY2(smile < 0.05, qPrintable(QString::number(smile)));
        QVERIFY2(corners < 0.05, qPrintable(QString::number(corners)));
        QVERIFY2(corners16 > 0.1, qPrintable(QString::number(corners16)));
        QVERIFY2(std::abs(jaw - jawTruth) < 0.15 && std::abs(lips - lipsTruth) < 0.15,
                 qPrintable(QString("%1 %2").arg(jaw).arg(lips)));

        // The talking performance as a whole: issue 6's targets still hold with speech over the expressions.
        const Run eval = runCli({"eval", path("p.coart"), path("talk/performance.mkv"), "--actor", "ann", "--truth",
                                path("talk/truth.csv")});
        QVERIFY2(eval.code == 0, eval.err.constData());
        const QJsonObject m = QJsonDocument::fromJson(eval.out).object();
        qInfo("talking: actuation MAE %.3f, active muscle %.3f, neutral %.3f", m["actuation_mae"].toDouble(),
              m["active_muscle_accuracy"].toDouble(), m["neutral_accuracy"].toDouble());
        // Measured 0.038 / 0.939 / 0.965: smiles while talking are co-articulations the single rule names one of.
        QVERIFY(m["actuation_mae"].toDouble() <= 0.08);
        QVERIFY(m["active_muscle_accuracy"].toDouble() >= 0.90);
        QVERIFY(m["neutral_accuracy"].toDouble() >= 0.95);
    }

    void paperTemplateProjectKeepsWorking()
    {
        // A project made with the 16-muscle template (tests/data/template-16.json is `coart template default` of the
        // release before the jaw): its template is stored with it, so its actors, curves, characters and packs keep
        // the 16 muscles while new projects get 19.
        const QString old = path("paper.coart");
        if (!QFile::exists(old))
            QSKIP("needs talkingIsNotASmile's project");
        const Run e = runCli({"eval", old, path("talk/performance.mkv"), "--actor", "ann", "--truth", path("talk/truth.csv")});
        QVERIFY2(e.code == 0, e.err.constData());
        const QJsonObject m = QJsonDocument::fromJson(e.out).object();
        QCOMPARE(m["per_muscle_mae"].toObject().size(), 16);
        // The bundled character, drawn for 19 muscles, imports without its open-mouth states.
        const Run c = runCli({"character", "import", old, qEnvironmentVariable("COART_SOURCE_DIR") + "/characters/pip"});
        QVERIFY2(c.code == 0, c.err.constData());
        QVERIFY2(c.out.contains("48 states"), c.out.constData());
        const Run r = runCli({"render", old, "--character", "pip", "--curves", path("talk-16.csv"), "--size", "100x120",
                              "--out", path("talk-16.mp4")});
        QVERIFY2(r.code == 0, r.err.constData());
        // OpenFace columns: no AU25/AU26 without the jaw.
        const Run o = runCli({"analyze", old, path("talk/performance.mkv"), "--actor", "ann", "--out", path("talk-16-of.csv"),
                              "--columns", "openface"});
        QVERIFY2(o.code == 0, o.err.constData());
        const Table of = readTable(path("talk-16-of.csv"));
        QVERIFY(of.header.contains(" AU17_r") && !of.header.contains(" AU25_r") && !of.header.contains(" AU26_r"));
        // Its actor pack goes into another project of the same template, and is refused by a 19-muscle one with
        // the reason on one line.
        QCOMPARE(runCli({"export", old, "--actor", "ann", "--out", path("ann-16.zip")}).code, 0);
        QCOMPARE(runCli({"new", path("paper2.coart"), "--template",
                        qEnvironmentVariable("COART_SOURCE_DIR") + "/tests/data/template-16.json"}).code, 0);
        const Run in16 = runCli({"import", path("ann-16.zip"), path("paper2.coart")});
        QVERIFY2(in16.code == 0, in16.err.constData());
        QCOMPARE(runCli({"new", path("jaw.coart")}).code, 0);
        const Run in19 = runCli({"import", path("ann-16.zip"), path("jaw.coart")});
        QCOMPARE(in19.code, 1);
        QVERIFY2(in19.err.contains("16 muscles") && in19.err.contains("against 19"), in19.err.constData());
        QCOMPARE(in19.err.trimmed().count('\n'), 0);
    }

    void badInputLeavesTheProjectAsItWas()
    {
        const QString project = path("bad.coart");
        QCOMPARE(runCli({"new", project}).code, 0);
        // A manifest naming a missing video.
        QDir().mkpath(path("broken"));
        QFile in(path("session/manifest.json"));
        QVERIFY(in.open(QIODevice::ReadOnly));
        QByteArray manifest = in.readAll();
        for (const char* f : {"neutral.mkv", "smile.mkv"})
            QFile::copy(path("session/") + f, path("broken/") + f);
        QFile out(path("broken/manifest.json"));
        QVERIFY(out.open(QIODevice::WriteOnly));
        out.write(manifest);
        out.close();
        const Run missing = runCli({"train", project, "--actor", "ann", "--session", path("broken/manifest.json")});
        QCOMPARE(missing.code, 1);
        QVERIFY2(missing.err.contains("clip \"forehead-raise\""), missing.err.constData());
        QCOMPARE(missing.err.trimmed().count('\n'), 0);
        const QJsonObject after = info(project);
        QCOMPARE(after["actors"].toInt(), 0);
        QCOMPARE(after["models"].toInt(), 0);
        QCOMPARE(after["clips"].toInt(), 0);
        // An actor that does not exist, a truth file that does not match.
        QVERIFY(runCli({"analyze", project, path("perf/performance.mkv"), "--actor", "nobody", "--out", path("x.csv")})
                    .err.contains("no actor \"nobody\""));
        // curves.csv is not a truth file: its header is refused, naming the file and the line.
        const Run wrongTruth = runCli({"eval", path("p.coart"), path("perf/performance.mkv"), "--actor", "ann", "--truth",
                                       path("curves.csv")});
        QCOMPARE(wrongTruth.code, 1);
        QVERIFY2(wrongTruth.err.startsWith("coart eval: " + path("curves.csv").toUtf8() + ": line 1: "),
                 wrongTruth.err.constData());
        QCOMPARE(wrongTruth.err.count('\n'), 1);
    }
};

QTEST_GUILESS_MAIN(TestWorkflow)
#include "test_workflow.moc"
