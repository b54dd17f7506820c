// The studio's take player with a take that carries its sound and mouth cues (issue 25): it plays the sound on the
// frames' clock (here, where there is no sound card, on its own clock after saying once that there is no audio
// output), shows the waveform and the cue track under the curves, lets the artist fix a cue by hand — its shape
// from the track's context menu, a boundary dragged — each one undoable step, and renders an MP4 with the sound.
#include "core/audio/AudioDecoder.h"
#include "db/Project.h"
#include "db/TakeAudio.h"
#include "tests/support/CoartProcess.h"
#include "tests/support/Ffmpeg.h"
#include "tests/support/ScriptedPrompts.h"
#include "ui/MainWindow.h"
#include "ui/ProjectDocument.h"
#include "ui/TakePlayer.h"
#include "ui/TakeSoundTrack.h"

#include <QApplication>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QMenu>
#include <QProcess>
#include <QPushButton>
#include <QTemporaryDir>
#include <QTimer>
#include <QUndoStack>
#include <QtTest>

using namespace coart;

namespace {

using coart::test::ffmpeg;

} // namespace

class TestTakePlayer : public QObject {
    Q_OBJECT
    QTemporaryDir dir_;
    QString path(const QString& name) const { return dir_.filePath(name); }

private slots:
    void initTestCase()
    {
        QVERIFY(dir_.isValid());
        const QByteArray error = test::makeSmallTrainedActor(dir_.path(), 1);
        QVERIFY2(error.isEmpty(), error.constData());
        const test::CliRun character = test::runCoart({"character", "import", path("p.coart"),
                                                       qEnvironmentVariable("COART_SOURCE_DIR") + "/characters/pip"});
        QVERIFY2(character.code == 0, character.err.constData());
        // The synthetic performance speaking (espeak-ng), analysed into a take with its sound and cues.
        QProcess espeak;
        espeak.start("espeak-ng", {"-w", path("say.wav"), "Bob may bake a pie."});
        QVERIFY2(espeak.waitForFinished(30000) && espeak.exitCode() == 0, espeak.readAllStandardError().constData());
        // The sound cut to the performance's second, so the container says 30 frames.
        const QByteArray muxed = ffmpeg({"-i", path("perf/performance.mkv"), "-t", "1", "-i", path("say.wav"), "-map",
                                         "0:v", "-map", "1:a", "-c:v", "copy", "-c:a", "flac", path("say.mkv")});
        QVERIFY2(muxed.isEmpty(), muxed.constData());
        const test::CliRun analyze = test::runCoart({"analyze", path("p.coart"), path("say.mkv"), "--actor", "ann",
                                                     "--take", "say", "--lipsync"});
        QVERIFY2(analyze.code == 0, analyze.err.constData());
    }

    void playsShowsAndFixesTheCues()
    {
        ui::MainWindow w;
        test::ScriptedPrompts prompts;
        prompts.install(w);
        QVERIFY(w.openProject(path("p.coart")));
        w.resize(1280, 900);
        w.show();
        QVERIFY(QTest::qWaitForWindowExposed(&w));
        const auto info = w.project()->takes().find("say");
        QVERIFY(info);
        w.playTake(info->id);
        ui::TakePlayer* player = w.takePlayer();
        QVERIFY(player && player->isVisibleTo(&w));
        QVERIFY(player->setCharacter("pip"));
        // The sound as stored: the video's track at espeak-ng's 22 050 Hz, kept at its rate.
        QVERIFY(player->sound().has_value());
        QCOMPARE(player->sound()->sampleRate, 22050);
        const AudioClip stream = decodeAudio(path("say.mkv").toStdString(), {22050});
        QCOMPARE(player->sound()->samples.size(), stream.samples.size());
        ui::TakeSoundTrack* track = player->soundTrack();
        QVERIFY(track && track->isVisibleTo(&w));
        const MouthCueTrack stored = db::TakeAudioStore(w.project()->connection()).cues(info->id);
        QVERIFY(stored.size() > 3);
        QCOMPARE(track->cues().size(), stored.size());
        // The picture shows the cue of each frame (pip talks with its drawings).
        int voiced = 0;
        for (int f = 0; f < player->frameCount(); ++f) {
            player->seek(f);
            voiced += player->shownMouth() != MouthShape::X;
        }
        QVERIFY2(voiced >= 5, qPrintable(QString("%1 voiced frames").arg(voiced)));

        // Play: no sound card here — said once, and the frames still play to the end on the player's clock.
        player->seek(0);
        player->play(true);
        QTRY_COMPARE_WITH_TIMEOUT(player->currentFrame(), player->frameCount() - 1, 10000);
        QTRY_VERIFY(!player->isPlaying());
        const QString said = player->soundMessage();
        if (!said.isEmpty())
            QVERIFY2(said.contains("No sound") && said.contains("no audio output"), qPrintable(said));
        qInfo("sound output: %s", said.isEmpty() ? "an audio device played it" : qPrintable(said));
        player->play(true); // a second Play says nothing new
        QTRY_VERIFY_WITH_TIMEOUT(!player->isPlaying(), 10000);
        QCOMPARE(player->soundMessage(), said);

        // A cue's shape from the track's context menu: one undoable step.
        QUndoStack* undo = w.document()->undoStack();
        const int steps = undo->count();
        std::size_t pick = 0;
        while (pick < stored.size() && (stored[pick].shape == MouthShape::D || stored[pick].end - stored[pick].start < 0.05))
            ++pick;
        QVERIFY(pick < stored.size());
        const double middle = (stored[pick].start + stored[pick].end) / 2;
        const QPoint at(static_cast<int>(track->xOf(middle)), track->height() - 8);
        QCOMPARE(track->cueAt(at.x()), static_cast<int>(pick));
        QTimer::singleShot(0, this, [] {
            auto* menu = qobject_cast<QMenu*>(QApplication::activePopupWidget());
            QVERIFY(menu);
            for (QAction* a : menu->actions())
                if (a->text() == "Shape D")
                    menu->setActiveAction(a);
            QTest::keyClick(menu, Qt::Key_Return);
        });
        QContextMenuEvent menuEvent(QContextMenuEvent::Mouse, at, track->mapToGlobal(at));
        QApplication::sendEvent(track, &menuEvent);
        QCOMPARE(undo->count(), steps + 1);
        MouthCueTrack changed = db::TakeAudioStore(w.project()->connection()).cues(info->id);
        QCOMPARE(changed[pick].shape, MouthShape::D);
        QCOMPARE(track->cues()[pick].shape, MouthShape::D);
        undo->undo();
        QCOMPARE(db::TakeAudioStore(w.project()->connection()).cues(info->id)[pick].shape, stored[pick].shape);
        QCOMPARE(track->cues()[pick].shape, stored[pick].shape);
        undo->redo();
        QCOMPARE(db::TakeAudioStore(w.project()->connection()).cues(info->id)[pick].shape, MouthShape::D);

        // A boundary dragged with the mouse: the cue before ends and the cue after starts where it was let go.
        // The first boundary after a cue of more than 0.1 s, moved 0.04 s earlier (more than a frame stays).
        std::size_t b = 1;
        while (b < stored.size() && stored[b - 1].end - stored[b - 1].start <= 0.1)
            ++b;
        QVERIFY(b < stored.size());
        const int from = static_cast<int>(std::lround(track->xOf(stored[b].start)));
        const int y = track->height() - 8;
        QCOMPARE(track->boundaryAt(from), static_cast<int>(b));
        const int to = static_cast<int>(std::lround(track->xOf(stored[b].start - 0.04)));
        QVERIFY2(to < from - 1, qPrintable(QString("the track is %1 px wide, 1 s is %2 px")
                                               .arg(track->width())
                                               .arg(track->xOf(1) - track->xOf(0))));
        QTest::mousePress(track, Qt::LeftButton, {}, QPoint(from, y));
        QMouseEvent move(QEvent::MouseMove, QPointF(to, y), track->mapToGlobal(QPointF(to, y)), Qt::NoButton,
                         Qt::LeftButton, Qt::NoModifier);
        QApplication::sendEvent(track, &move);
        QTest::mouseRelease(track, Qt::LeftButton, {}, QPoint(to, y));
        QCOMPARE(undo->count(), steps + 2);
        const MouthCueTrack dragged = db::TakeAudioStore(w.project()->connection()).cues(info->id);
        QVERIFY2(dragged[b].start < stored[b].start, qPrintable(QString::number(dragged[b].start)));
        QCOMPARE(dragged[b - 1].end, dragged[b].start);
        QCOMPARE(dragged[b].end, stored[b].end);
        undo->undo();
        changed = db::TakeAudioStore(w.project()->connection()).cues(info->id);
        QCOMPARE(changed[b].start, stored[b].start);
        QCOMPARE(changed[b - 1].end, stored[b - 1].end);
        undo->undo();
        QCOMPARE(db::TakeAudioStore(w.project()->connection()).cues(info->id)[pick].shape, stored[pick].shape);
        QCOMPARE(undo->count(), steps + 2); // both still there to redo
        undo->redo();
        undo->redo();
        QCOMPARE(db::TakeAudioStore(w.project()->connection()).cues(info->id)[b].start, dragged[b].start);
        QCOMPARE(track->cues()[b].start, dragged[b].start);

        // Render…: an MP4 with the take's sound, as long as its frames.
        prompts.answers = {path("say.mp4")};
        player->findChild<QPushButton*>("renderTake")->click();
        QVERIFY2(prompts.errors.isEmpty(), qPrintable(prompts.errors.join("; ")));
        QVERIFY2(!prompts.written.isEmpty() && prompts.written.last().contains("with its sound"),
                 qPrintable(prompts.written.join("; ")));
        QProcess probe;
        probe.start("ffprobe", {"-v", "error", "-show_entries", "stream=codec_type,codec_name,duration", "-of", "json",
                                path("say.mp4")});
        QVERIFY(probe.waitForFinished(30000) && probe.exitCode() == 0);
        QJsonObject video, audio;
        for (const auto& st : QJsonDocument::fromJson(probe.readAllStandardOutput()).object()["streams"].toArray())
            (st.toObject()["codec_type"].toString() == "audio" ? audio : video) = st.toObject();
        QCOMPARE(audio["codec_name"].toString(), QString("aac"));
        QVERIFY2(std::abs(audio["duration"].toString().toDouble() - video["duration"].toString().toDouble()) <= 1 / 30.0,
                 qPrintable(audio["duration"].toString()));
        QVERIFY(prompts.unexpected.isEmpty());
    }
};

QTEST_MAIN(TestTakePlayer)
#include "test_takeplayer.moc"
