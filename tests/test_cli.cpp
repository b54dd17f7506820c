// app: the `coart` command line as other tools meet it — exit codes, one-line errors, JSON output.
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
    if (!p.waitForFinished(300000))
        qFatal("coart did not finish");
    return {p.exitStatus() == QProcess::NormalExit ? p.exitCode() : -1, p.readAllStandardOutput(),
            p.readAllStandardError()};
}

} // namespace

class TestCli : public QObject {
    Q_OBJECT
private slots:
    void helpAndVersion()
    {
        const Run help = coart({"--help"});
        QCOMPARE(help.code, 0);
        QVERIFY(help.out.contains("template"));
        QVERIFY(help.out.contains("demo"));
        QVERIFY(help.out.contains("train"));
        QCOMPARE(coart({"--version"}).code, 0);
        QVERIFY(coart({"no-such-command"}).code != 0);
        QVERIFY(coart({}).code != 0);
    }

    void templateRoundTrip()
    {
        QTemporaryDir dir;
        const QString file = dir.filePath("t.json");
        QCOMPARE(coart({"template", "default", "--out", file}).code, 0);
        const Run check = coart({"template", "check", file});
        QCOMPARE(check.code, 0);
        QVERIFY(check.out.contains("16 muscles, 9 gestures, 9 regions"));
        const Run dump = coart({"template", "default"});
        const QJsonObject j = QJsonDocument::fromJson(dump.out).object();
        QCOMPARE(j["format"].toString(), QString("coart-template"));
        QCOMPARE(j["regions"].toArray().size(), 9);
    }

    void badTemplateFile()
    {
        QTemporaryDir dir;
        const QString file = dir.filePath("bad.json");
        QFile f(file);
        QVERIFY(f.open(QIODevice::WriteOnly));
        f.write("{\"format\": \"coart-template\", \"version\": 1, \"name\": 3}");
        f.close();
        const Run r = coart({"template", "check", file});
        QCOMPARE(r.code, 1);
        QVERIFY2(r.err.startsWith("coart template check: " + file.toUtf8()), r.err.constData());
        QCOMPARE(r.err.count('\n'), 1); // one line
        QCOMPARE(coart({"template", "check", dir.filePath("missing.json")}).code, 1);
    }

    void demoRunsEndToEnd()
    {
        QTemporaryDir dir;
        const Run r = coart({"demo", "--out", dir.path(), "--seconds", "3", "--character",
                             qEnvironmentVariable("COART_SOURCE_DIR") + "/characters/pip"});
        QVERIFY2(r.code == 0, r.err.constData());
        QVERIFY(r.out.contains("[7/7] done"));
        for (const char* f : {"demo.mp4", "curves.csv", "curves.png", "demo-frame.png", "session/manifest.json"})
            QVERIFY2(QFile::exists(dir.filePath(f)), f);
        QFile f(dir.filePath("demo-report.json"));
        QVERIFY(f.open(QIODevice::ReadOnly));
        const QJsonObject report = QJsonDocument::fromJson(f.readAll()).object();
        QCOMPARE(report["frames"].toInt(), 90);
        QVERIFY(report["actuation_mae"].toDouble() < 0.15);
        // The project holds the trained actor and both characters.
        const QJsonObject info = QJsonDocument::fromJson(coart({"info", dir.filePath("demo.coart"), "--json"}).out).object();
        QCOMPARE(info["models"].toInt(), 1);
        QCOMPARE(info["characters"].toInt(), 2);
    }
};

QTEST_GUILESS_MAIN(TestCli)
#include "test_cli.moc"
