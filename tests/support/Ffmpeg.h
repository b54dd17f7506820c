#pragma once
// The ffmpeg command-line tool, run quietly, for the tests that make their own media (a performance with a voice or
// a tone as its sound track, a delayed WAV).
#include <QByteArray>
#include <QProcess>
#include <QStringList>

namespace coart::test {

/// Runs `ffmpeg -hide_banner -loglevel error -y ARGS…`; returns its error output when it fails, else an empty string.
inline QByteArray ffmpeg(const QStringList& args)
{
    QProcess p;
    p.start("ffmpeg", QStringList{"-hide_banner", "-loglevel", "error", "-y"} + args);
    if (!p.waitForFinished(60000) || p.exitCode() != 0)
        return "ffmpeg " + args.join(' ').toUtf8() + ": " + p.readAllStandardError();
    return {};
}

} // namespace coart::test
