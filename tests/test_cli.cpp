// app: the `coart` command line as other tools meet it — exit codes, one-line errors, JSON output.
#include "tests/support/CoartProcess.h"
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QTemporaryDir>
#include <QtTest>

namespace {

using Run = coart::test::CliRun;

Run runCli(const QStringList& args) { return coart::test::runCoart(args); }

} // namespace

class TestCli : public QObject {
    Q_OBJECT
private slots:
    void helpAndVersion()
    {
        const Run help = runCli({"--help"});
        QCOMPARE(help.code, 0);
        QVERIFY(help.out.contains("template"));
        QVERIFY(help.out.contains("demo"));
        QVERIFY(help.out.contains("train"));
        const Run version = runCli({"--version"});
        QCOMPARE(version.code, 0);
        // The version comes from CMake's project(VERSION) and the git revision (cmake/CoartVersion.cmake), as this
        // test's definition does; a new project records the same one as its creator.
        QVERIFY2(version.out.startsWith("coart " COART_EXPECTED_VERSION " (SQLite 3."), version.out.constData());
        QTemporaryDir dir;
        const QString project = dir.filePath("v.coart");
        QCOMPARE(runCli({"new", project}).code, 0);
        const Run info = runCli({"info", project, "--json"});
        QCOMPARE(info.code, 0);
        QVERIFY2(info.out.contains("\"created_by\": \"coart " COART_EXPECTED_VERSION " (SQLite 3."), info.out.constData());
        QVERIFY(runCli({"no-such-command"}).code != 0);
        QVERIFY(runCli({}).code != 0);
    }

    void templateRoundTrip()
    {
        QTemporaryDir dir;
        const QString file = dir.filePath("t.json");
        QCOMPARE(runCli({"template", "default", "--out", file}).code, 0);
        const Run check = runCli({"template", "check", file});
        QCOMPARE(check.code, 0);
        QVERIFY(check.out.contains("19 muscles, 10 gestures, 9 regions"));
        const Run dump = runCli({"template", "default"});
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
        const Run r = runCli({"template", "check", file});
        QCOMPARE(r.code, 1);
        QVERIFY2(r.err.startsWith("coart template check: " + file.toUtf8()), r.err.constData());
        QCOMPARE(r.err.count('\n'), 1); // one line
        QCOMPARE(runCli({"template", "check", dir.filePath("missing.json")}).code, 1);
    }

    void corruptBytesAreEscapedInTheMessage()
    {
        // A template whose bytes are not UTF-8, with a control character: the JSON reader's message quotes them.
        QTemporaryDir dir;
        const QString file = dir.filePath("bad.json");
        QFile f(file);
        QVERIFY(f.open(QIODevice::WriteOnly));
        f.write("{\"format\": \"\xff\xfe\x1b[31m\"}");
        f.close();
        const Run r = runCli({"template", "check", file});
        QCOMPARE(r.code, 1);
        QVERIFY2(r.err.startsWith("coart template check: " + file.toUtf8()), r.err.constData());
        QCOMPARE(r.err.count('\n'), 1);
        QVERIFY2(r.err.contains("\\xFF"), r.err.constData());
        QVERIFY2(!r.err.contains('\xff') && !r.err.contains('\x1b'), r.err.constData());
        QVERIFY(QString::fromUtf8(r.err).toUtf8() == r.err); // valid UTF-8: decodes and encodes back unchanged
    }

    void demoRunsEndToEnd()
    {
        QTemporaryDir dir;
        const Run r = runCli({"demo", "--out", dir.path(), "--seconds", "3", "--character",
                             qEnvironmentVariable("COART_SOURCE_DIR") + "/characters/pip"});
        QVERIFY2(r.code == 0, r.err.constData());
        QVERIFY(r.out.contains("[7/7] done"));
        for (const char* f : {"demo.mp4", "curves.csv", "curves.png", "demo-frame.png", "session/manifest.json"})
            QVERIFY2(QFile::exists(dir.filePath(f)), f);
        QFile f(dir.filePath("demo-report.json"));
        QVERIFY(f.open(QIODevice::ReadOnly));
        const QJsonObject report = QJsonDocument::fromJson(f.readAll()).object();
        QCOMPARE(report["frames"].toInt(), 90);
        // Measured 0.008 / 1.0 / 1.0 (3 s, actor 3, pip): bounds a regression would cross.
        qInfo("demo: actuation MAE %.4f, active muscle %.3f, neutral %.3f", report["actuation_mae"].toDouble(),
              report["active_muscle_accuracy"].toDouble(), report["neutral_accuracy"].toDouble());
        QVERIFY(report["actuation_mae"].toDouble() < 0.02);
        QVERIFY(report["active_muscle_accuracy"].toDouble() >= 0.97);
        QVERIFY(report["neutral_accuracy"].toDouble() >= 0.97);
        // The project holds the trained actor and both characters.
        const QJsonObject info = QJsonDocument::fromJson(runCli({"info", dir.filePath("demo.coart"), "--json"}).out).object();
        QCOMPARE(info["models"].toInt(), 1);
        QCOMPARE(info["characters"].toInt(), 2);
    }
};

QTEST_GUILESS_MAIN(TestCli)
#include "test_cli.moc"
