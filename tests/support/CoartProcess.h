#pragma once
// Running the `coart` command line from a test, as other tools meet it: exit code, standard output and error.
#include <QByteArray>
#include <QProcess>
#include <QStringList>
#include <QtGlobal>

namespace coart::test {

struct CliRun {
    int code; ///< the exit code, -1 when the process crashed
    QByteArray out, err;
};

/// Runs $COART_BIN_DIR/coart with `args` (the CTest environment sets COART_BIN_DIR).
inline CliRun runCoart(const QStringList& args, int timeoutMs = 600000)
{
    QProcess p;
    p.start(qEnvironmentVariable("COART_BIN_DIR") + "/coart", args);
    if (!p.waitForFinished(timeoutMs))
        qFatal("coart did not finish");
    return {p.exitStatus() == QProcess::NormalExit ? p.exitCode() : -1, p.readAllStandardOutput(),
            p.readAllStandardError()};
}

/// The small trained actor the CLI and studio tests share, made through the CLI in `dir`: a synthetic session
/// (identity 5, markers, 15 fps so synthesis and training stay quick) trained as actor "ann" into `dir`/p.coart,
/// and a `seconds`-long unseen performance in `dir`/perf (performance.mkv, truth.csv). Returns the first failing
/// step's standard error, or an empty string.
inline QByteArray makeSmallTrainedActor(const QString& dir, int seconds)
{
    const QStringList steps[] = {
        {"synth", "session", "--identity", "5", "--seed", "1", "--markers", "--fps", "15", "--out", dir + "/session"},
        {"synth", "performance", "--identity", "5", "--seed", "2", "--seconds", QString::number(seconds), "--markers",
         "--out", dir + "/perf"},
        {"new", dir + "/p.coart"},
        {"train", dir + "/p.coart", "--actor", "ann", "--session", dir + "/session/manifest.json", "--folds", "0"},
    };
    for (const QStringList& step : steps) {
        const CliRun run = runCoart(step);
        if (run.code != 0)
            return step.join(' ').toUtf8() + ": " + (run.err.isEmpty() ? QByteArray("failed") : run.err);
    }
    return {};
}

} // namespace coart::test
