// The actor workflow through the command line, as a user runs it: synthesise a session, train, analyse,
// evaluate — with bounded accuracy — and the bad inputs that must leave the project as it was.
#include <QDir>
#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QTemporaryDir>
#include <QtTest>

namespace {

struct Run {
    int code;
    QByteArray out, err;
};

Run coart(const QStringList& args)
{
    QProcess p;
    p.start(qEnvironmentVariable("COART_BIN_DIR") + "/coart", args);
    if (!p.waitForFinished(600000))
        qFatal("coart did not finish");
    return {p.exitStatus() == QProcess::NormalExit ? p.exitCode() : -1, p.readAllStandardOutput(),
            p.readAllStandardError()};
}

QJsonObject info(const QString& project)
{
    return QJsonDocument::fromJson(coart({"info", project, "--json"}).out).object();
}

} // namespace

class TestWorkflow : public QObject {
    Q_OBJECT
private:
    QTemporaryDir dir_;
    QString path(const QString& name) const { return dir_.filePath(name); }

private slots:
    void initTestCase()
    {
        QVERIFY(dir_.isValid());
        QCOMPARE(coart({"synth", "session", "--identity", "3", "--seed", "1", "--markers", "--out", path("session")}).code, 0);
        QCOMPARE(coart({"synth", "performance", "--identity", "3", "--seed", "2", "--seconds", "6", "--markers", "--out",
                        path("perf")}).code, 0);
        QCOMPARE(coart({"new", path("p.coart")}).code, 0);
    }

    void trainAnalyseEvaluate()
    {
        const Run train = coart({"train", path("p.coart"), "--actor", "ann", "--session", path("session/manifest.json"),
                                 "--json", "--folds", "3"});
        QVERIFY2(train.code == 0, train.err.constData());
        const QJsonObject report = QJsonDocument::fromJson(train.out).object();
        QCOMPARE(report["regions"].toArray().size(), 9);
        QVERIFY(report["summary"].toObject().contains("cross_validation"));
        // The markers aligner found the face in every frame of every clip.
        for (const auto& c : report["clips"].toArray())
            QCOMPARE(c.toObject()["found"].toInt(), c.toObject()["frames"].toInt());
        const QJsonObject stored = info(path("p.coart"));
        QCOMPARE(stored["models"].toInt(), 1);
        QCOMPARE(stored["clips"].toInt(), 10); // the session's media went into the project

        const Run analyze = coart({"analyze", path("p.coart"), path("perf/performance.mkv"), "--actor", "ann", "--out",
                                   path("curves.csv")});
        QVERIFY2(analyze.code == 0, analyze.err.constData());
        QFile csv(path("curves.csv"));
        QVERIFY(csv.open(QIODevice::ReadOnly));
        const QList<QByteArray> lines = csv.readAll().trimmed().split('\n');
        QCOMPARE(lines.size(), 1 + 180);
        QVERIFY(lines[0].startsWith("frame,time,found,frontalis-left,"));

        const Run eval = coart({"eval", path("p.coart"), path("perf/performance.mkv"), "--actor", "ann", "--truth",
                                path("perf/truth.csv")});
        QVERIFY2(eval.code == 0, eval.err.constData());
        const QJsonObject m = QJsonDocument::fromJson(eval.out).object();
        qInfo("single: actuation MAE %.3f, active muscle %.3f, neutral %.3f, %.0f fps", m["actuation_mae"].toDouble(),
              m["active_muscle_accuracy"].toDouble(), m["neutral_accuracy"].toDouble(), m["fps"].toDouble());
        QCOMPARE(m["frames"].toInt(), 180);
        // Regression bounds under today's measured figures (see the README); the targets are higher.
        QVERIFY(m["actuation_mae"].toDouble() <= 0.08);
        QVERIFY(m["active_muscle_accuracy"].toDouble() >= 0.65);
        QVERIFY(m["neutral_accuracy"].toDouble() >= 0.85);
        QVERIFY(m["per_muscle_mae"].toObject().contains("mentalis"));
        QVERIFY(m["per_region"].toObject().contains("mouth-left"));

        const Run sep = coart({"eval", path("p.coart"), path("perf/performance.mkv"), "--actor", "ann", "--truth",
                               path("perf/truth.csv"), "--mode", "separate"});
        QCOMPARE(sep.code, 0);
        qInfo("separate: actuation MAE %.3f",
              QJsonDocument::fromJson(sep.out).object()["actuation_mae"].toDouble());
    }

    void badInputLeavesTheProjectAsItWas()
    {
        const QString project = path("bad.coart");
        QCOMPARE(coart({"new", project}).code, 0);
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
        const Run missing = coart({"train", project, "--actor", "ann", "--session", path("broken/manifest.json")});
        QCOMPARE(missing.code, 1);
        QVERIFY2(missing.err.contains("clip \"forehead-raise\""), missing.err.constData());
        QCOMPARE(missing.err.trimmed().count('\n'), 0);
        const QJsonObject after = info(project);
        QCOMPARE(after["actors"].toInt(), 0);
        QCOMPARE(after["models"].toInt(), 0);
        QCOMPARE(after["clips"].toInt(), 0);
        // An actor that does not exist, a truth file that does not match.
        QVERIFY(coart({"analyze", project, path("perf/performance.mkv"), "--actor", "nobody", "--out", path("x.csv")})
                    .err.contains("no actor \"nobody\""));
        QCOMPARE(coart({"eval", path("p.coart"), path("perf/performance.mkv"), "--actor", "ann", "--truth",
                        path("curves.csv")}).code, 1);
    }
};

QTEST_GUILESS_MAIN(TestWorkflow)
#include "test_workflow.moc"
