// coart-studio — the CoArt Studio desktop application.
//   coart-studio [PROJECT.coart]                    open the studio (on a project; without one, on the last one)
//   coart-studio DRAWING.png|svg|ora|psd            the last project, with a new character made of the drawing
//   coart-studio --screenshot OUT.png PROJECT.coart  save a picture of the window with the project open, and exit
//       [--character NAME [--region REGION] [--pose MUSCLE=LEVEL,…] [--view window|regions|states|pose]]
//       with the character open in its editor: the whole window, or one of its three panes
//       [--character NAME --region R --pick-frame MUSCLE:STATE [--clip LABEL]]   the clip frame picker of a state
//       [--take NAME [--character NAME] [--frame N]]      the take playing in the centre, at frame N
//       [--live VIDEO [--character NAME] [--frame N]]     the live preview window, previewing VIDEO up to frame N
//       [--wizard-page PAGE --wizard-session DIR [--wizard-actor NAME]]
//       the training wizard driven with the session folder's clips up to PAGE (ui/wizard/WizardScreenshot.h)
#include "core/Error.h"
#include "core/Version.h"
#include "core/io/FrameHeap.h"
#include "ui/CharacterEditor.h"
#include "ui/ClipFramePicker.h"
#include "ui/DiscretisationEditor.h"
#include "ui/LivePreview.h"
#include "ui/MainWindow.h"
#include "ui/OpenWithArt.h"
#include "ui/PosePreview.h"
#include "ui/ProjectDocument.h"
#include "ui/RecentProjects.h"
#include "ui/RegionEditor.h"
#include "ui/RegionView.h"
#include "ui/StudioScreenshot.h"
#include "ui/TakePlayer.h"
#include "ui/wizard/WizardScreenshot.h"

#include <QApplication>
#include <QCommandLineParser>
#include <QFileInfo>
#include <QSettings>
#include <QEventLoop>
#include <QTemporaryDir>
#include <QTimer>

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <utility>

namespace {

/// Opens `character` in the editor as --region/--pose say; an error message, or empty.
QString showCharacter(coart::ui::MainWindow& window, const QString& character, const QString& region,
                      const QString& pose)
{
    const auto info = window.project()->characters().find(character.toStdString());
    if (!info)
        return QString("%1: no character \"%2\"").arg(QString::fromStdString(window.project()->path().string()), character);
    window.editCharacter(info->id);
    coart::ui::CharacterEditor* editor = window.characterEditor();
    if (!region.isEmpty())
        editor->regionEditor()->view()->selectRegion(region);
    const coart::FaceTemplate& t = window.document()->faceTemplate();
    for (const QString& item : pose.split(',', Qt::SkipEmptyParts)) {
        const QStringList kv = item.split('=');
        const int m = kv.size() == 2 ? t.muscleIndex(kv[0].trimmed().toStdString()) : -1;
        bool ok = false;
        const double level = kv.size() == 2 ? kv[1].toDouble(&ok) : 0;
        if (m < 0 || !ok)
            return QString("--pose %1: expected MUSCLE=LEVEL with a muscle of template \"%2\"")
                .arg(item, QString::fromStdString(t.name));
        editor->posePreview()->setLevel(m, level);
    }
    return {};
}

/// The take player on take `take` at `frame`, driving `character` (empty: the first); an error message, or empty.
QString showTake(coart::ui::MainWindow& window, const QString& take, const QString& character, int frame)
{
    const auto info = window.project()->takes().find(take.toStdString());
    if (!info)
        return QString("%1: no take \"%2\"").arg(QString::fromStdString(window.project()->path().string()), take);
    window.playTake(info->id);
    coart::ui::TakePlayer* player = window.takePlayer();
    if (!character.isEmpty() && !player->setCharacter(character))
        return QString("%1: no character \"%2\"").arg(QString::fromStdString(window.project()->path().string()), character);
    player->seek(frame);
    return {};
}

/// The live preview of `video` with the project's first model and `character` (empty: the first), run until
/// frame `frame` is shown (or the video ends): the picture of its window, or a null image with `error` set.
QImage liveScreenshot(coart::ui::MainWindow& window, const QString& video, const QString& character, int frame,
                      QSize size, QString& error)
{
    coart::ui::LivePreview* preview = window.openLivePreview();
    preview->setAttribute(Qt::WA_DontShowOnScreen);
    preview->resize(size);
    preview->show();
    if (!character.isEmpty())
        preview->setCharacters({character});
    preview->setSource(video);
    QEventLoop loop;
    QObject::connect(preview, &coart::ui::LivePreview::frameShown, &loop, [&](int shown) {
        if (shown >= frame)
            loop.quit();
    });
    QObject::connect(preview, &coart::ui::LivePreview::stopped, &loop, &QEventLoop::quit);
    QObject::connect(preview, &coart::ui::LivePreview::failed, &loop, [&](const QString&, const QString& text) {
        error = text;
        loop.quit();
    });
    if (!preview->start())
        return {};
    loop.exec();
    if (!error.isEmpty())
        return {};
    QApplication::processEvents();
    const QImage picture = preview->grab().toImage(); // running, as the user sees it
    preview->stop();
    return picture;
}

} // namespace

int main(int argc, char** argv)
{
    // --help and --version print and exit, so they need no display (help2man runs them on a build machine).
    for (int i = 1; i < argc; ++i)
        if (!std::strcmp(argv[i], "--help") || !std::strcmp(argv[i], "-h") || !std::strcmp(argv[i], "--version") ||
            !std::strcmp(argv[i], "-v"))
            setenv("QT_QPA_PLATFORM", "offscreen", 0);
    coart::keepHeapForFrames(); // per-frame buffers stay in the heap (core/io/FrameHeap.h)
    QApplication app(argc, argv);
    QApplication::setApplicationName("CoArt Studio");
    QApplication::setOrganizationName("CoArt");
    QApplication::setApplicationVersion(coart::kFullVersion);

    QCommandLineParser parser;
    parser.setApplicationDescription("CoArt Studio — co-articulation region analysis for control of 2D characters");
    parser.addHelpOption();
    parser.addVersionOption();
    parser.addOption({"screenshot", "Save a PNG of the window (with PROJECT open) to FILE and exit.", "FILE"});
    parser.addOption({"character", "With --screenshot: open character NAME in its editor.", "NAME"});
    parser.addOption({"region", "With --character: select REGION in the region editor.", "REGION"});
    parser.addOption({"pose", "With --character: set pose sliders, e.g. zygomaticus-major-left=1,mentalis=0.5.", "LEVELS"});
    parser.addOption({"view", "With --character: window (default), regions, states or pose.", "PANE", "window"});
    parser.addOption({"pick-frame", "With --character and --region: the clip frame picker of MUSCLE:STATE.", "MUSCLE:STATE"});
    parser.addOption({"clip", "With --pick-frame: the clip, as the picker lists it (default: the first).", "LABEL"});
    parser.addOption({"take", "With --screenshot: play take NAME in the centre (--character: the character it drives).", "NAME"});
    parser.addOption({"live", "With --screenshot: the live preview of VIDEO (--character: the character it drives).", "VIDEO"});
    parser.addOption({"frame", "With --take or --live: the frame to show (default 0 for a take, 30 live).", "N"});
    parser.addOption({"size", "With --screenshot: the window's size, WxH (default 960x600, 1400x860 with --character).", "WxH"});
    parser.addOption({"wizard-page", "With --screenshot: the training wizard's page PAGE (actor, source, source-live, neutral, a "
                                     "gesture, GESTURE-live, coarticulation, review, regions, train, report).", "PAGE"});
    parser.addOption({"wizard-session", "With --wizard-page: the session folder whose clips the wizard stores.", "DIR"});
    parser.addOption({"wizard-actor", "With --wizard-page: the actor's name (default ann).", "NAME", "ann"});
    parser.addPositionalArgument("PROJECT", "The project file (*.coart) to open; or a drawing (PNG, SVG, OpenRaster, PSD) "
                                            "to make a character of, in the last project.");
    parser.process(app);
    const QStringList args = parser.positionalArguments();

    const QString screenshot = parser.value("screenshot");
    // A screenshot is rendered off screen at a fixed size with settings of its own (an Open Recent list of just
    // PROJECT, the user's list and window layout untouched), so the picture is the same on every machine and display.
    const QTemporaryDir settingsDir;
    if (!screenshot.isEmpty())
        QSettings::setPath(QSettings::NativeFormat, QSettings::UserScope, settingsDir.path());
    coart::ui::MainWindow window;
    if (!screenshot.isEmpty()) {
        coart::ui::StudioPrompts prompts = coart::ui::StudioPrompts::dialogs(&window);
        prompts.showError = [](const QString&, const QString& text) {
            std::fprintf(stderr, "coart-studio: %s\n", qPrintable(text));
        };
        window.setPrompts(prompts);
        window.setAttribute(Qt::WA_DontShowOnScreen);
        const bool take = parser.isSet("take"), live = parser.isSet("live");
        const bool editor = parser.isSet("character") && !take && !live;
        QSize size = editor || take ? QSize(1400, 860) : live ? QSize(1280, 820) : QSize(960, 600);
        if (parser.isSet("size")) {
            const QStringList wh = parser.value("size").split('x');
            size = wh.size() == 2 ? QSize(wh[0].toInt(), wh[1].toInt()) : QSize();
            if (size.width() < 200 || size.height() < 150) {
                std::fprintf(stderr, "coart-studio: --size %s: expected WxH of at least 200x150\n", qPrintable(parser.value("size")));
                return 1;
            }
        }
        window.resize(size);
        window.show();
        if (!args.isEmpty() && !window.openProject(args.first()))
            return 1;
        QImage picture;
        if (parser.isSet("wizard-page")) {
            QString error;
            picture = window.project() ? coart::ui::wizardScreenshot(window, parser.value("wizard-page"),
                                                                     parser.value("wizard-session"),
                                                                     parser.value("wizard-actor"), error)
                                       : QImage();
            if (picture.isNull()) {
                std::fprintf(stderr, "coart-studio: %s\n", qPrintable(error.isEmpty() ? "--wizard-page needs a PROJECT" : error));
                return 1;
            }
            if (!picture.save(screenshot)) {
                std::fprintf(stderr, "coart-studio: %s: cannot write the screenshot\n", qPrintable(screenshot));
                return 1;
            }
            return 0;
        }
        if ((take || live) && !window.project()) {
            std::fprintf(stderr, "coart-studio: --take and --live need a PROJECT\n");
            return 1;
        }
        if (take || live) {
            bool ok = true;
            const int frame = parser.value("frame").isEmpty() ? (live ? 30 : 0) : parser.value("frame").toInt(&ok);
            QString error = ok ? QString() : QString("--frame %1: expected a frame number").arg(parser.value("frame"));
            if (error.isEmpty() && take) {
                error = showTake(window, parser.value("take"), parser.value("character"), frame);
                QApplication::processEvents();
                picture = window.grab().toImage();
            } else if (error.isEmpty()) {
                window.hide(); // the preview's window alone
                picture = liveScreenshot(window, parser.value("live"), parser.value("character"), frame, size, error);
            }
            if (!error.isEmpty()) {
                std::fprintf(stderr, "coart-studio: %s\n", qPrintable(error));
                return 1;
            }
        } else if (editor) {
            if (!window.project()) {
                std::fprintf(stderr, "coart-studio: --character needs a PROJECT\n");
                return 1;
            }
            const QString error = showCharacter(window, parser.value("character"), parser.value("region"), parser.value("pose"));
            if (!error.isEmpty()) {
                std::fprintf(stderr, "coart-studio: %s\n", qPrintable(error));
                return 1;
            }
            QApplication::processEvents();
            if (parser.isSet("pick-frame")) {
                const QStringList mk = parser.value("pick-frame").split(':');
                const int m = mk.size() == 2 ? window.document()->faceTemplate().muscleIndex(mk[0].toStdString()) : -1;
                const int k = mk.size() == 2 ? mk[1].toInt() : 0;
                if (m < 0 || k < 1) {
                    std::fprintf(stderr, "coart-studio: --pick-frame %s: expected MUSCLE:STATE\n", qPrintable(parser.value("pick-frame")));
                    return 1;
                }
                coart::ui::ClipFramePicker* picker = window.characterEditor()->discretisationEditor()->pickFromClip(m, k);
                const QStringList clips = picker ? picker->clipLabels() : QStringList();
                const QString clip = parser.isSet("clip") ? parser.value("clip") : clips.value(0);
                if (!picker || !picker->chooseClip(clip)) {
                    std::fprintf(stderr, "coart-studio: --clip %s: not among the project's clips (%s)\n", qPrintable(clip),
                                 qPrintable(clips.join(", ")));
                    return 1;
                }
                QApplication::processEvents();
                if (!picker->grab().toImage().save(screenshot)) {
                    std::fprintf(stderr, "coart-studio: %s: cannot write the screenshot\n", qPrintable(screenshot));
                    return 1;
                }
                return 0;
            }
            const QString view = parser.value("view");
            coart::ui::CharacterEditor* e = window.characterEditor();
            QWidget* pane = view == "regions" ? static_cast<QWidget*>(e->regionEditor())
                            : view == "states" ? static_cast<QWidget*>(e->discretisationEditor()->parentWidget())
                            : view == "pose"   ? static_cast<QWidget*>(e->posePreview())
                            : view == "window" ? static_cast<QWidget*>(&window)
                                               : nullptr;
            if (!pane) {
                std::fprintf(stderr, "coart-studio: --view %s: expected window, regions, states or pose\n", qPrintable(view));
                return 1;
            }
            picture = pane->grab().toImage();
        } else {
            picture = coart::ui::studioScreenshot(window);
        }
        if (!picture.save(screenshot)) {
            std::fprintf(stderr, "coart-studio: %s: cannot write the screenshot\n", qPrintable(screenshot));
            return 1;
        }
        return 0;
    }
    window.show();
    QString project = args.isEmpty() ? QString() : args.first();
    // A drawing handed over by the desktop's Open With becomes a character of the last project (ui/OpenWithArt.h).
    QString art;
    if (!project.isEmpty() && coart::ui::artKindOf(project) != coart::ui::ArtKind::None)
        art = std::exchange(project, QString());
    // Without a project on the command line the studio reopens the last one, as it was left.
    if (project.isEmpty()) {
        const QStringList recent = coart::ui::RecentProjects().paths();
        if (!recent.isEmpty() && QFileInfo::exists(recent.first()))
            project = recent.first();
    }
    if (!project.isEmpty())
        window.openProject(project);
    if (!art.isEmpty())
        QTimer::singleShot(0, &window, [&window, art] { coart::ui::openArtFile(window, art); });
    return QApplication::exec();
}
