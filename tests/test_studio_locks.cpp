// ui + db: the studio never loses work beside other programs (issue "every write through the document"). A real
// project file, the real studio window, Qt's real file dialogs listing the project's folder, and the real `coart`
// command line writing the same file from another process:
// - SQLite's POSIX locks survive a file dialog on the project's folder (the studio's dialogs never read the files
//   they list), and a read behind SQLite's back — which does cancel them, as Qt's own dialog shows — is noticed and
//   the locks taken again;
// - the sequence that corrupted a project (locks lost, a `coart` command writing beside the studio, the studio
//   writing again, then closing) ends with a file that opens clean and holds every write;
// - a change made by another program reloads the studio and clears its undo stack, so no undo writes over it;
// - an import is one undoable step: undo takes it back whole and older edits never write over it;
// - a second studio on the same file is told that it is open elsewhere.
#include "core/render/CharacterFolder.h"
#include "core/render/CharacterPack.h"
#include "core/svg/SvgRasterizer.h"
#include "db/CharacterStore.h"
#include "db/FileLocks.h"
#include "db/Project.h"
#include "tests/support/CoartProcess.h"
#include "tests/support/ScriptedPrompts.h"
#include "ui/MainWindow.h"
#include "ui/NameOnlyIconProvider.h"
#include "ui/NoticeBar.h"
#include "ui/ProjectDocument.h"
#include "ui/StudioPrompts.h"
#include "ui/commands/CharacterCommands.h"

#include <QApplication>
#include <QElapsedTimer>
#include <QFileDialog>
#include <QFileSystemModel>
#include <QProcess>
#include <QTemporaryDir>
#include <QTimer>
#include <QUndoStack>
#include <QtTest>

#include <functional>

#include <fcntl.h>
#include <unistd.h>

using coart::ui::MainWindow;
using coart::ui::ProjectDocument;
using FileCheck = coart::ui::ProjectDocument::FileCheck;

namespace {

QString pipFolder() { return qEnvironmentVariable("COART_SOURCE_DIR") + "/characters/pip"; }

bool studioHoldsLocks(const QString& project)
{
    const auto holders = coart::db::lockHolders(project.toStdString());
    return holders && holders->self;
}

// What any reader in the process does to a file (a thumbnailer, a hash, a MIME sniff): open, read, close.
void readBehindSqlite(const QString& file)
{
    const int fd = ::open(file.toLocal8Bit().constData(), O_RDONLY);
    QVERIFY2(fd >= 0, qPrintable(file));
    char buffer[16];
    QVERIFY(::read(fd, buffer, sizeof buffer) > 0);
    ::close(fd);
}

// Lists `folder` in `dialog` as a user who opens it sees it, and waits until the dialog has looked up the icon
// and the type of every file there (its model gathers them on a thread), then closes it. With `until`, it goes
// on asking (up to 20 s) until `until()` holds: on a loaded machine the gatherer thread takes its time.
void browse(QFileDialog& dialog, const QString& folder, int expectedFiles, const std::function<bool()>& until = {})
{
    dialog.setDirectory(folder);
    dialog.setViewMode(QFileDialog::Detail); // the Type column too
    dialog.show();
    auto* model = dialog.findChild<QFileSystemModel*>();
    QVERIFY(model);
    const QModelIndex root = model->index(folder);
    QTRY_VERIFY_WITH_TIMEOUT(model->rowCount(root) >= expectedFiles, 10000);
    QElapsedTimer waited;
    waited.start();
    for (int pass = 0; until ? !until() && waited.elapsed() < 20000 : pass < 3; ++pass) {
        for (int row = 0; row < model->rowCount(root); ++row) {
            model->data(model->index(row, 0, root), Qt::DecorationRole);
            model->data(model->index(row, 2, root), Qt::DisplayRole);
        }
        QTest::qWait(300);
    }
    dialog.close();
}

} // namespace

class TestStudioLocks : public QObject {
    Q_OBJECT
private:
    QTemporaryDir dir_;
    coart::test::ScriptedPrompts prompts_;
    int projects_ = 0;

    /// A new project folder holding p.coart with pip in it, and the studio open on it.
    QString openNewProject(MainWindow& w)
    {
        const QString folder = dir_.filePath(QString("p%1").arg(++projects_));
        QDir().mkpath(folder);
        const QString path = folder + "/p.coart";
        {
            coart::db::Project p = coart::db::Project::create(path.toStdString());
            p.characters().save(coart::loadCharacterFolder(pipFolder().toStdString(), coart::ui::svgRasterizer(),
                                                           p.faceTemplate()));
        }
        prompts_ = {};
        prompts_.install(w);
        if (!w.openProject(path))
            qWarning() << prompts_.errors;
        return path;
    }

    long long pipId(const MainWindow& w) { return w.project()->characters().find("pip")->id; }

private slots:
    void initTestCase() { QVERIFY(dir_.isValid()); }

    void dialogsNeverReadTheFilesTheyList()
    {
        MainWindow w;
        const QString path = openNewProject(w);
        QVERIFY(w.document());
        QVERIFY2(studioHoldsLocks(path), "the open project holds SQLite's locks");
        const QString folder = QFileInfo(path).absolutePath();

        // The hazard: Qt's own dialog with its own icon provider reads the listed files to find their types —
        // the project, its -wal and -shm — and each close cancels SQLite's locks for the whole process.
        {
            QFileDialog stock(&w, "stock");
            stock.setOption(QFileDialog::DontUseNativeDialog);
            browse(stock, folder, 3, [&] { return !studioHoldsLocks(path); });
        }
        QVERIFY2(!studioHoldsLocks(path), "Qt's default dialog no longer cancels the locks: the hazard is gone?");
        // The document notices (its timer does this once a second) and takes them again.
        QCOMPARE(w.document()->checkFile(), FileCheck::LocksRestored);
        QVERIFY(studioHoldsLocks(path));

        // The studio's own dialog, as File ▸ Open and every import show it: the locks stay.
        bool checked = false;
        QTimer::singleShot(0, this, [&] {
            auto* dialog = qobject_cast<QFileDialog*>(QApplication::activeModalWidget());
            QVERIFY(dialog);
            QVERIFY(dialog->testOption(QFileDialog::DontUseNativeDialog));
            QVERIFY(dynamic_cast<coart::ui::NameOnlyIconProvider*>(dialog->iconProvider()));
            browse(*dialog, folder, 3);
            checked = true;
            dialog->reject();
        });
        const QString chosen = coart::ui::StudioPrompts::dialogs(&w).openFile("Import Character Pack", "All (*)");
        QVERIFY(checked);
        QVERIFY(chosen.isEmpty());
        QVERIFY2(studioHoldsLocks(path), "the studio's file dialog cancelled SQLite's locks");
        QCOMPARE(w.document()->checkFile(), FileCheck::Unchanged);
    }

    void aSecondWriterBesideTheStudioLosesNothing()
    {
        MainWindow w;
        const QString path = openNewProject(w);
        ProjectDocument& doc = *w.document();
        const long long pip = pipId(w);

        // The sequence that left a file that no longer opened: the studio's locks cancelled behind SQLite's back,
        // a `coart` command writing the file (and, finding no other user, checkpointing and deleting the log the
        // studio writes into), the studio writing again, then closing.
        // The database file alone: the lock on -shm stays, but without the one on the file another program that
        // closes it takes it exclusively and deletes the log.
        readBehindSqlite(path);
        QVERIFY(!studioHoldsLocks(path));
        QCOMPARE(doc.checkFile(), FileCheck::LocksRestored);
        QVERIFY(studioHoldsLocks(path));

        const auto cli = coart::test::runCoart({"character", "copy", path, "pip", "pip-from-cli"});
        QVERIFY2(cli.code == 0, cli.err.constData());
        QVERIFY2(QFileInfo::exists(path + "-wal"), "the command deleted the log of a project still open");
        QCOMPARE(doc.checkFile(), FileCheck::ChangedElsewhere);

        QVERIFY(doc.push(new coart::ui::SetFeatherCommand(doc, pip, 13)));
        w.closeProject();

        coart::db::Project reopened = coart::db::Project::open(path.toStdString());
        QCOMPARE(QString::fromStdString(reopened.integrityCheck()), QString("ok"));
        QVERIFY2(reopened.characters().find("pip-from-cli"), "the other program's write was lost");
        QCOMPARE(reopened.characters().load(pip).featherPixels, 13);
    }

    void anotherProgramsChangeIsNeverUndoneOver()
    {
        MainWindow w;
        const QString path = openNewProject(w);
        ProjectDocument& doc = *w.document();
        const long long pip = pipId(w);
        const int feather = doc.character(pip).featherPixels;

        QVERIFY(doc.push(new coart::ui::SetFeatherCommand(doc, pip, feather + 4)));
        QCOMPARE(doc.undoStack()->count(), 1);
        int resets = 0;
        connect(&doc, &ProjectDocument::reset, this, [&] { ++resets; });

        // Another program renames the character the studio's undo step would write back.
        const auto cli = coart::test::runCoart({"character", "rename", path, "pip", "pop"});
        QVERIFY2(cli.code == 0, cli.err.constData());

        // A command made from what the views showed before is refused, and changes nothing.
        QVERIFY(!doc.push(new coart::ui::SetFeatherCommand(doc, pip, feather + 9)));
        QVERIFY2(doc.lastError().contains("changed outside"), qPrintable(doc.lastError()));
        QCOMPARE(resets, 1);
        // Said where it is seen, above the editors, until dismissed (the status bar was overwritten or off-screen).
        QVERIFY(!w.noticeBar()->isHidden());
        QVERIFY2(w.noticeBar()->text().contains("changed by another program"), qPrintable(w.noticeBar()->text()));
        QCOMPARE(doc.undoStack()->count(), 0); // nothing left to undo over the rename
        QCOMPARE(QString::fromStdString(doc.project().characters().load(pip).name), QString("pop"));
        QCOMPARE(doc.character(pip).featherPixels, feather + 4);
        QCOMPARE(doc.checkFile(), FileCheck::Unchanged);

        // Edits go on from the file as it is.
        QVERIFY(doc.push(new coart::ui::SetFeatherCommand(doc, pip, feather + 1)));
        QCOMPARE(doc.project().characters().load(pip).featherPixels, feather + 1);
        QCOMPARE(QString::fromStdString(doc.project().characters().load(pip).name), QString("pop"));
    }

    void anImportIsOneUndoableStep()
    {
        MainWindow w;
        openNewProject(w);
        ProjectDocument& doc = *w.document();
        const long long pip = pipId(w);
        const coart::Character original = doc.project().characters().load(pip);

        // A new version of pip as a pack: another feather, its regions' order reversed.
        coart::Character version2 = original;
        version2.featherPixels = original.featherPixels + 7;
        std::reverse(version2.regions.begin(), version2.regions.end());
        const QString pack = dir_.filePath("pip-v2.zip");
        coart::writeCharacterPack(version2, doc.faceTemplate(), pack.toStdString());

        // Three edits, then the import, then undo and redo in every order: the file always equals what the
        // stack shows. (Consecutive feather edits merge into one step, hence the region order between them.)
        auto regionOrder = [](const coart::Character& c) {
            std::vector<std::string> names;
            for (const auto& r : c.regions)
                names.push_back(r.name);
            return names;
        };
        using State = std::pair<int, std::vector<std::string>>;
        const auto stateOf = [&](const coart::Character& c) { return State{c.featherPixels, regionOrder(c)}; };
        std::vector<std::string> rotated = regionOrder(original);
        std::rotate(rotated.begin(), rotated.begin() + 1, rotated.end());
        std::vector<State> expected = {stateOf(original)};
        QVERIFY(doc.push(new coart::ui::SetFeatherCommand(doc, pip, original.featherPixels + 1)));
        expected.push_back({original.featherPixels + 1, regionOrder(original)});
        QVERIFY(doc.push(new coart::ui::SetRegionOrderCommand(doc, pip, rotated)));
        expected.push_back({original.featherPixels + 1, rotated});
        QVERIFY(doc.push(new coart::ui::SetFeatherCommand(doc, pip, original.featherPixels + 3)));
        expected.push_back({original.featherPixels + 3, rotated});
        prompts_.trigger(w, "actionImportCharacterPack", {pack, "yes"});
        QVERIFY2(prompts_.errors.isEmpty(), qPrintable(prompts_.errors.join('\n')));
        expected.push_back(stateOf(version2));
        QCOMPARE(doc.undoStack()->count(), 4);
        QVERIFY(doc.undoStack()->text(3).startsWith("Replace character pip"));

        const auto fileMatchesStack = [&] {
            const coart::Character stored = doc.project().characters().load(pip);
            return stateOf(stored) == expected[std::size_t(doc.undoStack()->index())] &&
                   stateOf(doc.character(pip)) == stateOf(stored);
        };
        QVERIFY(fileMatchesStack());
        // Every order: down to the start and back up one step at a time, then jumps through setIndex.
        for (int i = 4; i > 0; --i) {
            doc.undoStack()->undo();
            QVERIFY2(fileMatchesStack(), qPrintable(QString("after undo to %1").arg(doc.undoStack()->index())));
        }
        for (int i = 0; i < 4; ++i) {
            doc.undoStack()->redo();
            QVERIFY2(fileMatchesStack(), qPrintable(QString("after redo to %1").arg(doc.undoStack()->index())));
        }
        for (int index : {1, 3, 0, 4, 2, 4}) {
            doc.undoStack()->setIndex(index);
            QVERIFY2(fileMatchesStack(), qPrintable(QString("at index %1").arg(index)));
        }
        QVERIFY(prompts_.unexpected.isEmpty());

        // Declining the replacement changes nothing.
        prompts_.trigger(w, "actionImportCharacterPack", {pack, "no"});
        QCOMPARE(doc.undoStack()->count(), 4);
        QCOMPARE(doc.undoStack()->index(), 4);
        QVERIFY(fileMatchesStack());
    }

    void aProjectDeletedWhileOpenIsSaidAndItsWorkSaved()
    {
        MainWindow w;
        const QString path = openNewProject(w);
        ProjectDocument& doc = *w.document();
        const long long pip = pipId(w);
        QVERIFY(doc.push(new coart::ui::SetFeatherCommand(doc, pip, 17)));
        QVERIFY(QFile::remove(path));
        prompts_.errors.clear();
        QCOMPARE(doc.checkFile(), FileCheck::Gone);
        QCOMPARE(prompts_.errors.size(), 1);
        QVERIFY2(prompts_.errors.first().contains("moved or deleted") &&
                     prompts_.errors.first().contains("Save a Copy"),
                 qPrintable(prompts_.errors.first()));
        QCOMPARE(doc.checkFile(), FileCheck::Gone); // said once
        QCOMPARE(prompts_.errors.size(), 1);
        QVERIFY(!w.noticeBar()->isHidden()); // and it stays said, above the editors
        QVERIFY(w.noticeBar()->text().contains("Save a Copy"));
        // Edits still go into the open file, and Save a Copy writes all of it out.
        QVERIFY(doc.push(new coart::ui::SetFeatherCommand(doc, pip, 19)));
        const QString rescued = QFileInfo(path).absolutePath() + "/rescued.coart";
        prompts_.trigger(w, "actionSaveCopy", {rescued});
        w.closeProject();
        coart::db::Project copy = coart::db::Project::open(rescued.toStdString());
        QCOMPARE(copy.characters().load(pip).featherPixels, 19);
        QCOMPARE(QString::fromStdString(copy.integrityCheck()), QString("ok"));
    }

    void aSecondStudioIsToldTheProjectIsOpen()
    {
        MainWindow first;
        const QString path = openNewProject(first);
        first.closeProject();

        QProcess other;
        other.start(qEnvironmentVariable("COART_BIN_DIR") + "/coart-studio", {path});
        QVERIFY(other.waitForStarted());
        auto othersHold = [&] {
            const auto h = coart::db::lockHolders(path.toStdString());
            return h && !h->others.empty();
        };
        QTRY_VERIFY_WITH_TIMEOUT(othersHold(), 20000);

        MainWindow second;
        prompts_.install(second);
        prompts_.answers = {"yes"};
        QVERIFY(second.openProject(path));
        QVERIFY2(prompts_.answers.isEmpty(), "the studio did not ask about the other program");
        QVERIFY(second.isReadOnly());
        second.closeProject();
        other.kill();
        other.waitForFinished();
    }
};

QTEST_MAIN(TestStudioLocks)
#include "test_studio_locks.moc"
