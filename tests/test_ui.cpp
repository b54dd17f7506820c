// ui: the studio's main window in a real (offscreen) Qt window: the template view, the start page with the example
// project, a drawing opened with the studio.
#include "core/io/DataPaths.h"
#include "db/Project.h"
#include "db/TakeAudio.h"
#include "tests/support/ScriptedPrompts.h"
#include "ui/GuideViewer.h"
#include "ui/MainWindow.h"
#include "ui/OpenWithArt.h"
#include "ui/RecentProjects.h"
#include "ui/StartPage.h"

#include <QImage>
#include <QListWidget>
#include <QPushButton>
#include <QScrollBar>
#include <QSettings>
#include <QStandardPaths>
#include <QStatusBar>
#include <QTemporaryDir>
#include <QTextBlock>
#include <QTextBrowser>
#include <QTreeWidget>
#include <QtTest>

class TestUi : public QObject {
    Q_OBJECT
    QTemporaryDir settings_;

private slots:
    void initTestCase()
    {
        // The user's recent projects and the example's copy stay out of reach: settings and data of the test's own.
        QSettings::setPath(QSettings::NativeFormat, QSettings::UserScope, settings_.path());
        QStandardPaths::setTestModeEnabled(true);
        QFile::remove(coart::ui::exampleProjectCopy());
    }

    void showsTheTemplate()
    {
        coart::ui::MainWindow w;
        w.show();
        QVERIFY(QTest::qWaitForWindowExposed(&w));
        const QTreeWidget* view = w.templateView();
        QCOMPARE(view->topLevelItemCount(), 9);
        QCOMPARE(view->topLevelItem(6)->text(0), QString("mouth-left"));
        QCOMPARE(view->topLevelItem(6)->childCount(), 4); // zygomaticus, buccinator, depressor, lips-apart
        const QImage shot = w.grab().toImage();
        QVERIFY(!shot.isNull());
        QCOMPARE(shot.size(), w.size() * w.devicePixelRatio());
    }

    void startPageOpensTheExampleAndRecentProjects()
    {
        QTemporaryDir dir;
        const QString recent = dir.filePath("recent.coart");
        (void)coart::db::Project::create(recent.toStdString());
        coart::ui::RecentProjects().clear();
        coart::ui::RecentProjects().add(dir.filePath("gone.coart")); // listed in the menu, but not on the page
        coart::ui::RecentProjects().add(recent);
        coart::ui::MainWindow w;
        coart::test::ScriptedPrompts prompts;
        prompts.install(w);
        w.show();
        QVERIFY(QTest::qWaitForWindowExposed(&w));
        auto* list = w.findChild<QListWidget*>("startRecentProjects");
        auto* example = w.findChild<QPushButton*>("startOpenExample");
        QVERIFY(list && example && list->isVisible());
        QCOMPARE(list->count(), 1);
        QCOMPARE(list->item(0)->data(Qt::UserRole).toString(), QFileInfo(recent).absoluteFilePath());

        // The example the build made (cmake/CoartInstall.cmake), opened as the user's own writable copy.
        QVERIFY2(QFileInfo::exists(QString::fromStdString(coart::exampleProjectFile().string())),
                 coart::exampleProjectFile().c_str());
        QVERIFY(example->isEnabled());
        QTest::mouseClick(example, Qt::LeftButton);
        QVERIFY2(prompts.errors.isEmpty(), qPrintable(prompts.errors.join("\n")));
        QVERIFY(w.project());
        QCOMPARE(QString::fromStdString(w.project()->path().string()), coart::ui::exampleProjectCopy());
        QVERIFY(!w.isReadOnly());
        QVERIFY(w.project()->characters().find("pip"));
        QVERIFY(!w.project()->takes().list().empty());
        QVERIFY(!w.project()->models().list().empty());
        // Its take talks: a voice stored with it, and the mouth cues the voice gives pip.
        const auto take = w.project()->takes().find("performance");
        QVERIFY(take);
        const coart::db::TakeAudioStore audio(w.project()->connection());
        const auto sound = audio.info(take->id);
        QVERIFY(sound && sound->duration() > 5.0);
        QVERIFY2(audio.cueCount(take->id) > 20, qPrintable(QString::number(audio.cueCount(take->id))));
        // The status line counts what the file holds, in English (it said "1 actors").
        QCOMPARE(w.statusBar()->currentMessage(),
                 coart::ui::exampleProjectCopy() +
                     QString(": 1 actor, %1 clips, 1 character, 1 take").arg(w.project()->clips().listAll().size()));
        QVERIFY(!list->isVisible()); // a project is open: the centre gives the next steps instead

        // Closed, the start page comes back with the example among the recent projects; activating one opens it.
        w.closeProject();
        QVERIFY(list->isVisible());
        QCOMPARE(list->count(), 2);
        QCOMPARE(list->item(0)->data(Qt::UserRole).toString(), coart::ui::exampleProjectCopy());
        emit list->itemActivated(list->item(1));
        QVERIFY(w.project());
        QCOMPARE(QString::fromStdString(w.project()->path().string()), QFileInfo(recent).absoluteFilePath());
    }

    void aDrawingOpenedWithTheStudioBecomesACharacter()
    {
        QTemporaryDir dir;
        const QString png = dir.filePath("face.png"), svg = dir.filePath("face.svg"), psd = dir.filePath("face.bin");
        QImage image(64, 80, QImage::Format_ARGB32);
        image.fill(Qt::white);
        QVERIFY(image.save(png));
        QFile::copy(QString::fromStdString((coart::bundledCharacterDir("pip") / "neutral.svg").string()), svg);
        QFile f(psd);
        QVERIFY(f.open(QIODevice::WriteOnly) && f.write(QByteArray("8BPS\0\1", 6)) == 6);
        f.close();
        using coart::ui::ArtKind;
        QCOMPARE(coart::ui::artKindOf(png), ArtKind::Flat);
        QCOMPARE(coart::ui::artKindOf(svg), ArtKind::Flat);
        QCOMPARE(coart::ui::artKindOf(psd), ArtKind::Layered); // by content: the name says nothing
        const QString project = dir.filePath("p.coart");
        (void)coart::db::Project::create(project.toStdString());
        QCOMPARE(coart::ui::artKindOf(project), ArtKind::None);

        coart::ui::MainWindow w;
        coart::test::ScriptedPrompts prompts;
        prompts.install(w);
        QVERIFY(!coart::ui::openArtFile(w, png)); // no project to put it in: said so
        QCOMPARE(prompts.errors.size(), 1);
        QVERIFY2(prompts.errors.first().contains("open or create a project first"), qPrintable(prompts.errors.first()));
        QVERIFY(w.openProject(project));
        prompts.answers = {"drawn", "512x512"}; // New Character's name and canvas; its file is the drawing
        QVERIFY(coart::ui::openArtFile(w, svg));
        QVERIFY2(prompts.unexpected.isEmpty(), qPrintable(prompts.unexpected.join("\n")));
        QCOMPARE(prompts.errors.size(), 1);
        const auto drawn = w.project()->characters().find("drawn");
        QVERIFY(drawn);
    }
    // Help ▸ User Guide shows the installed guide in the studio's own window, rendered from its Markdown with its
    // pictures; a link to another page follows there, Back returns (a desktop may open a .md file with a text
    // editor, a terminal program or nothing at all).
    void theUserGuideOpensInTheStudio()
    {
        coart::ui::MainWindow w;
        coart::test::ScriptedPrompts prompts;
        prompts.install(w);
        w.show();
        QAction* guide = w.findChild<QAction*>("actionUserGuide");
        QVERIFY(guide);
        guide->trigger();
        QVERIFY2(prompts.errors.isEmpty(), qPrintable(prompts.errors.join("\n")));
        auto* viewer = w.findChild<coart::ui::GuideViewer*>("guideViewer");
        QVERIFY(viewer && viewer->isVisible());
        QTextBrowser* b = viewer->browser();
        QVERIFY(b->source().toLocalFile().endsWith("user-guide.md"));
        const QString text = b->document()->toPlainText();
        QVERIFY2(text.contains("A first run") && !text.contains("## A first run"), qPrintable(text.left(300))); // rendered
        // Its pictures load from beside it.
        const QVariant picture =
            b->loadResource(QTextDocument::ImageResource, b->source().resolved(QUrl("images/studio-take.png")));
        QVERIFY(picture.isValid() && !picture.value<QByteArray>().isEmpty());
        // A link to a section (a GitHub heading anchor, as the pages use) scrolls to it.
        const int top = b->verticalScrollBar()->value();
        emit b->anchorClicked(QUrl("#training-an-actor-the-studios-wizard"));
        QVERIFY2(b->verticalScrollBar()->value() > top + 500, qPrintable(QString::number(b->verticalScrollBar()->value())));
        const QTextCursor heading = b->cursorForPosition(QPoint(4, 4));
        QVERIFY2(heading.block().text().startsWith("Training an actor"), qPrintable(heading.block().text()));
        // A link to the CLI reference follows in the same window; Back returns.
        emit b->anchorClicked(QUrl("cli.md"));
        QVERIFY(b->source().toLocalFile().endsWith("cli.md"));
        QVERIFY(b->document()->toPlainText().contains("coart analyze"));
        QVERIFY(b->isBackwardAvailable());
        b->backward();
        QVERIFY(b->source().toLocalFile().endsWith("user-guide.md"));
        // Asked again, the same window comes back.
        guide->trigger();
        QCOMPARE(w.findChildren<coart::ui::GuideViewer*>().size(), 1);
    }
};

QTEST_MAIN(TestUi)
#include "test_ui.moc"
