#include "ui/ExternalOpen.h"

#include <QDesktopServices>
#include <QProcess>
#include <QStandardPaths>
#include <QUrl>

namespace coart::ui {

void openExternally(const QString& path, QObject* owner, std::function<void(const QString& message)> failed)
{
    const QString xdg = QStandardPaths::findExecutable("xdg-open");
    if (xdg.isEmpty()) {
        if (!QDesktopServices::openUrl(QUrl::fromLocalFile(path)))
            failed(QObject::tr("%1: no program to open it (xdg-open is not installed)").arg(path));
        return;
    }
    auto* process = new QProcess(owner);
    process->setStandardOutputFile(QProcess::nullDevice());
    QObject::connect(process, &QProcess::finished, process, [process, path, failed](int code, QProcess::ExitStatus status) {
        if (status == QProcess::NormalExit && code != 0) {
            // Its last line says why ("xdg-open: no method available for opening '…'"); the lines before are the
            // browsers it tried.
            const QStringList lines = QString::fromLocal8Bit(process->readAllStandardError()).trimmed().split('\n');
            failed(QObject::tr("%1: no program opened it (%2)")
                       .arg(path, lines.last().isEmpty() ? QObject::tr("xdg-open ended with %1").arg(code) : lines.last()));
        }
        process->deleteLater();
    });
    QObject::connect(process, &QProcess::errorOccurred, process, [process, path, failed](QProcess::ProcessError e) {
        if (e != QProcess::FailedToStart)
            return;
        failed(QObject::tr("%1: could not start xdg-open to open it (%2)").arg(path, process->errorString()));
        process->deleteLater();
    });
    process->start(xdg, {path});
}

} // namespace coart::ui
