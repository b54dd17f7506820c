// Soak (`make soak`, not in `make test`): the live preview streaming for the equivalent of two hours at 30 fps —
// a GStreamer test source, not paced, so it runs as fast as the analysis — then recording a take. Every buffer of
// the live path is bounded (the plot's window, the kept frames, the latency ring): this asserts the bounds through
// the buffers' sizes and prints the resident memory once per streamed "minute" (1,800 frames) — the curve the
// issue asks for. Memory itself is reported, never asserted.
//   SOAK_FRAMES (default 216000: two hours at 30 fps) sets the length.
#include "tests/support/CoartProcess.h"
#include "ui/LivePreview.h"
#include "ui/ProjectDocument.h"

#include "db/Project.h"

#include <QSignalSpy>
#include <QTemporaryDir>
#include <QtTest>

#include <opencv2/videoio/registry.hpp>

#include <fstream>
#include <string>

using namespace coart;

namespace {

// Resident memory of this process in MB (VmRSS of /proc/self/status).
double residentMb()
{
    std::ifstream status("/proc/self/status");
    std::string key;
    while (status >> key) {
        if (key == "VmRSS:") {
            double kb = 0;
            status >> kb;
            return kb / 1024.0;
        }
        status.ignore(1 << 12, '\n');
    }
    return 0;
}

} // namespace

class SoakLive : public QObject {
    Q_OBJECT
private slots:
    void twoHoursOfStreamStayFlat()
    {
        if (!cv::videoio_registry::hasBackend(cv::CAP_GSTREAMER))
            QSKIP("this OpenCV has no GStreamer backend");
        const long long frames = qEnvironmentVariableIsSet("SOAK_FRAMES") ? qEnvironmentVariable("SOAK_FRAMES").toLongLong()
                                                                           : 216000;
        QTemporaryDir dir;
        const QByteArray error = test::makeSmallTrainedActor(dir.path(), 1);
        QVERIFY2(error.isEmpty(), error.constData());
        ui::ProjectDocument document(
            std::make_unique<db::Project>(db::Project::open(dir.filePath("p.coart").toStdString())), false);
        ui::LivePreview preview(document);
        QVERIFY(preview.setModel("ann/default"));
        // Not live: each frame waits for the analysis, none is dropped, and the stream runs as fast as it can.
        preview.setSource(QString("gst:videotestsrc is-live=false num-buffers=%1 pattern=ball ! "
                                  "video/x-raw,width=160,height=120,framerate=30/1 ! videoconvert ! "
                                  "video/x-raw,format=BGR ! appsink")
                              .arg(frames));
        constexpr int kMinute = 1800;
        std::vector<double> curve;
        bool recorded = false;
        // The window shows the latest frame of each batch the worker hands over, so not every frame number is
        // seen: each streamed minute is sampled at the first frame shown in it.
        QObject::connect(&preview, &ui::LivePreview::frameShown, &preview, [&](int frame) {
            if (frame / kMinute >= static_cast<int>(curve.size())) {
                curve.push_back(residentMb());
                qInfo("streamed minute %d: %.1f MB resident, %zu frames kept", frame / kMinute, curve.back(),
                      preview.analysedFrames().size());
            }
            // The take: the stream's last ten seconds.
            if (frame >= frames - 300 && !recorded) {
                recorded = true;
                QVERIFY(preview.startRecording("soak"));
            }
        });
        QSignalSpy stopped(&preview, &ui::LivePreview::stopped);
        QVERIFY(preview.start());
        QVERIFY(stopped.wait(6 * 3600 * 1000));
        QCOMPARE(stopped.first().first().toString(), QString());
        const LiveStats s = preview.stats();

        QString line;
        for (std::size_t m = 0; m < curve.size(); ++m)
            line += QString("%1%2").arg(m ? " " : "").arg(curve[m], 0, 'f', 1);
        qInfo("%lld frames analysed (%lld dropped) in %.0f s; resident MB per streamed minute: %s", s.analysed,
              s.dropped, s.seconds, qPrintable(line));
        if (curve.size() > 2)
            qInfo("after the first minute %.1f MB, at the end %.1f MB: %+.1f MB", curve[1], curve.back(),
                  curve.back() - curve[1]);

        // The bounds, through the buffers' sizes.
        QVERIFY(s.analysed > static_cast<long long>(ui::LivePreview::kKeptFrames));
        QVERIFY(preview.analysedFrames().size() <= ui::LivePreview::kKeptFrames);
        QVERIFY(s.latencySamples <= LivePipeline::kLatencyWindow);
        const auto take = document.project().takes().find("soak");
        QVERIFY(take);
        QVERIFY(take->frames > 0);
    }
};

QTEST_MAIN(SoakLive)
#include "soak_live.moc"
