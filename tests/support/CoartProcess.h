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

} // namespace coart::test
