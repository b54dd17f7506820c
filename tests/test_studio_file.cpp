// ui: the studio's File menu driven as a user would — its actions triggered, with the files they ask for supplied
// through the window's prompts (native dialogs cannot be driven) — on real projects, the bundled pip character
// and a small synthetic actor trained with the CLI. Cancel is pressed on the real progress dialog.
#include "db/CharacterStore.h"
#include "db/Project.h"
#include "tests/support/CoartProcess.h"
#include "tests/support/ScriptedPrompts.h"
#include "ui/FileMenu.h"
#include "ui/MainWindow.h"
#include "ui/NoticeBar.h"
#include "ui/ProjectDocument.h"
#include "ui/ProjectTree.h"
#include "ui/ProjectTreeModel.h"
#include "ui/commands/CharacterCommands.h"

#include <QAction>
#include <QDir>
#include <QFile>
#include <QImage>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QLabel>
#include <QMenu>
#include <QProcess>
#include <QProgressDialog>
#include <QPushButton>
#include <QSettings>
#include <QTemporaryDir>
#include <QUndoStack>
#include <QUndoView>
#include <QtTest>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/videoio.hpp>

#include <unistd.h>

#include <utility>

using FileCheck = coart::ui::ProjectDocument::FileCheck;

using coart::ui::MainWindow;

namespace {

QString pipFolder() { return qEnvironmentVariable("COART_SOURCE_DIR") + "/characters/pip"; }

using Group = coart::ui::ProjectTreeModel::Group;

const coart::ui::ProjectTreeModel& treeOf(const MainWindow& w) { return *w.projectTree()->treeModel(); }

QStringList childNames(const MainWindow& w, const QModelIndex& parent) { return treeOf(w).childNames(parent); }

QModelIndex actorsIndex(const MainWindow& w) { return treeOf(w).groupIndex(Group::Actors); }

QByteArray fileBytes(const QString& path)
{
    QFile f(path);
    return f.open(QIODevice::ReadOnly) ? f.readAll() : QByteArray();
}

} // namespace

class TestStudioFile : public QObject {
    Q_OBJECT
private:
    QTemporaryDir dir_;
    coart::test::ScriptedPrompts prompts_; ///< answers the window's questions, collects its errors
    QStringList& errors_ = prompts_.errors;
    QStringList& asked_ = prompts_.asked;

    QString path(const QString& name) const { return dir_.filePath(name); }

    void install(MainWindow& w) { prompts_.install(w); }
    void trigger(MainWindow& w, const char* name, const QStringList& answers) { prompts_.trigger(w, name, answers); }

    QStringList characters(const MainWindow& w) const { return childNames(w, treeOf(w).groupIndex(Group::Characters)); }

    /// Presses the progress dialog's Cancel button once `done` reaches `at` (the step waits for it).
    void cancelAt(MainWindow& w, qint64 at, qint64* seenTotal = nullptr)
    {
        connect(w.fileMenu(), &coart::ui::FileMenu::taskProgress, this,
                [at, seenTotal](qint64 done, qint64 total, QProgressDialog* dialog) {
                    if (seenTotal)
                        *seenTotal = total;
                    if (done >= at && !dialog->wasCanceled())
                        dialog->findChild<QPushButton*>()->click();
                });
    }

private slots:
    void initTestCase()
    {
        QVERIFY(dir_.isValid());
        // Open Recent lives in the user's settings: keep the test's own.
        QSettings::setPath(QSettings::NativeFormat, QSettings::UserScope, path("settings"));
        QCoreApplication::setOrganizationName("CoArtTest");
        QCoreApplication::setApplicationName("test_studio_file");
        if (qEnvironmentVariableIsSet("COART_RO_DIR") || qEnvironmentVariableIsSet("COART_RO_WHILE_OPEN"))
            return; // the read-only children (readOnlyFileOpensReadOnly, …) need none of the fixtures below
        // The fixtures every slot may use, made here so that each slot runs alone (`-functions` lists them): a
        // project holding pip and pip's pack, and a small synthetic actor — all made by the CLI as a user would
        // (tests/test_workflow.cpp trains the same actor).
        using coart::test::runCoart;
        const auto check = [](const coart::test::CliRun& r) { QVERIFY2(r.code == 0, r.err.constData()); };
        check(runCoart({"new", path("fixture-pip.coart")}));
        check(runCoart({"character", "import", path("fixture-pip.coart"), pipFolder()}));
        check(runCoart({"export", path("fixture-pip.coart"), "--character", "pip", "--out", path("fixture-pip.zip")}));
        check(runCoart({"synth", "session", "--identity", "3", "--seed", "1", "--markers", "--out", path("session")}));
        check(runCoart({"synth", "performance", "--identity", "3", "--seed", "2", "--seconds", "2", "--markers",
                        "--out", path("perf")}));
        check(runCoart({"new", path("actor.coart")}));
        check(runCoart({"train", path("actor.coart"), "--actor", "ann", "--session", path("session/manifest.json"),
                        "--folds", "0"}));
    }

    void init()
    {
        errors_.clear();
        asked_.clear();
    }

    void newImportExportReopen()
    {
        MainWindow w;
        install(w);
        w.show();
        QVERIFY(!w.findChild<QAction*>("actionSaveCopy")->isEnabled()); // nothing open yet
        // The centre says how to start: a project first, then what to do in it.
        const auto welcome = [&] { return w.findChild<QLabel*>("welcome")->text(); };
        QVERIFY2(welcome().contains("Open a project") && !welcome().contains("Select a character"), qPrintable(welcome()));
        trigger(w, "actionNewProject", {path("a")});                      // the suffix is added
        QVERIFY(w.project());
        QVERIFY2(welcome().contains("Select a character") && !welcome().contains("Open a project"), qPrintable(welcome()));
        QCOMPARE(QString::fromStdString(w.project()->path().string()), path("a.coart"));
        QVERIFY(w.windowTitle().contains(path("a.coart")));
        QCOMPARE(characters(w), QStringList());

        trigger(w, "actionImportCharacterFolder", {pipFolder()});
        QVERIFY2(errors_.isEmpty(), qPrintable(errors_.join("\n")));
        QCOMPARE(characters(w), QStringList{"pip"});

        trigger(w, "actionExportCharacterPack", {"pip", path("pip.zip")});
        QCOMPARE(asked_, QStringList{"pip"});
        QVERIFY(QFile::exists(path("pip.zip")));
        QVERIFY2(errors_.isEmpty(), qPrintable(errors_.join("\n")));

        // A second project gets the pack, with progress counted against the pack's images.
        qint64 total = 0, reports = 0;
        connect(w.fileMenu(), &coart::ui::FileMenu::taskProgress, this, [&](qint64, qint64 t, QProgressDialog*) {
            total = t;
            ++reports;
        });
        trigger(w, "actionNewProject", {path("b.coart")});
        QCOMPARE(characters(w), QStringList());
        trigger(w, "actionImportCharacterPack", {path("pip.zip")});
        QVERIFY2(errors_.isEmpty(), qPrintable(errors_.join("\n")));
        QCOMPARE(characters(w), QStringList{"pip"});
        QVERIFY(total > 10);
        QVERIFY(reports > total / 2);

        // New Project never writes over a file: an error naming it, and the window keeps its project.
        trigger(w, "actionNewProject", {path("a.coart")});
        QCOMPARE(errors_.size(), 1);
        QVERIFY2(errors_[0].contains(path("a.coart")), qPrintable(errors_[0]));
        QVERIFY(w.windowTitle().contains(path("b.coart")));
        QCOMPARE(characters(w), QStringList{"pip"});
        errors_.clear();

        trigger(w, "actionCloseProject", {});
        QVERIFY(!w.project());
        QCOMPARE(w.windowTitle(), QString("CoArt Studio"));
        QVERIFY(!treeOf(w).groupIndex(Group::Characters).isValid());

        // Reopen through Open Recent: b.coart is the most recent, then a.coart.
        const QList<QAction*> recent = w.fileMenu()->recentMenu()->actions();
        QVERIFY(recent.size() >= 2);
        QVERIFY(recent[0]->text().endsWith(path("b.coart")));
        QVERIFY(recent[1]->text().endsWith(path("a.coart")));
        recent[0]->trigger();
        QVERIFY(w.project());
        QVERIFY(!w.isReadOnly());
        QVERIFY(w.windowTitle().contains(path("b.coart")));
        QCOMPARE(characters(w), QStringList{"pip"});

        // Save a Copy: a project in its own right, while the window keeps the original.
        trigger(w, "actionSaveCopy", {path("b-copy.coart")});
        QVERIFY2(errors_.isEmpty(), qPrintable(errors_.join("\n")));
        QCOMPARE(QString::fromStdString(w.project()->path().string()), path("b.coart"));
        const auto copy = coart::db::Project::open(path("b-copy.coart").toStdString(),
                                                   coart::db::Project::Access::ReadOnly);
        QCOMPARE(copy.characters().list().size(), std::size_t(1));
        QCOMPARE(copy.characters().list()[0].name, std::string("pip"));
        // …and never over an existing file.
        trigger(w, "actionSaveCopy", {path("a.coart")});
        QCOMPARE(errors_.size(), 1);
        QVERIFY2(errors_[0].contains(path("a.coart")) && errors_[0].contains("already exists"),
                 qPrintable(errors_[0]));
    }

    void cancelledPackImportChangesNothing()
    {
        MainWindow w;
        install(w);
        trigger(w, "actionNewProject", {path("cancel-pack.coart")});
        cancelAt(w, 3);
        trigger(w, "actionImportCharacterPack", {path("fixture-pip.zip")});
        QVERIFY2(errors_.isEmpty(), qPrintable(errors_.join("\n")));
        QCOMPARE(characters(w), QStringList());
        QCOMPARE(w.project()->characters().list().size(), std::size_t(0));
        // The menu is usable again afterwards.
        QVERIFY(w.findChild<QAction*>("actionImportCharacterPack")->isEnabled());
    }

    void badPackIsReportedAndChangesNothing()
    {
        MainWindow w;
        install(w);
        trigger(w, "actionNewProject", {path("bad-pack.coart")});
        QFile bad(path("bad.zip"));
        QVERIFY(bad.open(QIODevice::WriteOnly));
        bad.write(QByteArray(4096, 'x'));
        bad.close();
        trigger(w, "actionImportCharacterPack", {path("bad.zip")});
        QCOMPARE(errors_.size(), 1);
        QVERIFY2(errors_[0].contains(path("bad.zip")), qPrintable(errors_[0]));
        QCOMPARE(characters(w), QStringList());
    }

    void corruptProjectKeepsThePreviousOne()
    {
        MainWindow w;
        install(w);
        QVERIFY(w.openProject(path("fixture-pip.coart")));
        const QString title = w.windowTitle();
        // Garbage, and a real project cut in half.
        QFile garbage(path("garbage.coart"));
        QVERIFY(garbage.open(QIODevice::WriteOnly));
        garbage.write("this is not a CoArt project, just text that ends in .coart\n");
        garbage.close();
        const QByteArray real = fileBytes(path("fixture-pip.coart"));
        QVERIFY(real.size() > 8192);
        QFile half(path("half.coart"));
        QVERIFY(half.open(QIODevice::WriteOnly));
        half.write(real.left(real.size() / 2));
        half.close();
        for (const QString& bad : {path("garbage.coart"), path("half.coart")}) {
            errors_.clear();
            trigger(w, "actionOpenProject", {bad});
            QCOMPARE(errors_.size(), 1);
            QVERIFY2(errors_[0].contains(bad), qPrintable(errors_[0]));
            QCOMPARE(QString::fromStdString(w.project()->path().string()), path("fixture-pip.coart"));
            QCOMPARE(w.windowTitle(), title);
            QCOMPARE(characters(w), QStringList{"pip"});
        }
    }

    void exportCurvesWritesOneRowPerFrame()
    {
        MainWindow w;
        install(w);
        QVERIFY(w.openProject(path("actor.coart")));
        QCOMPARE(childNames(w, actorsIndex(w)), QStringList{"ann"});
        // The actor's model and its session with the 11 clips training imported (neutral and 10 gestures).
        const QModelIndex ann = treeOf(w).index(0, 0, actorsIndex(w));
        QCOMPARE(childNames(w, ann), (QStringList{"model default", "session session"}));
        QCOMPARE(treeOf(w).rowCount(treeOf(w).index(1, 0, ann)), 11);
        QVERIFY(childNames(w, treeOf(w).index(1, 0, ann)).contains("neutral"));
        qint64 total = 0;
        connect(w.fileMenu(), &coart::ui::FileMenu::taskProgress, this,
                [&](qint64, qint64 t, QProgressDialog*) { total = t; });
        trigger(w, "actionExportCurvesVideo", {path("perf/performance.mkv"), "ann (default)", path("curves")});
        QVERIFY2(errors_.isEmpty(), qPrintable(errors_.join("\n")));
        QCOMPARE(asked_, QStringList{"ann (default)"});
        QCOMPARE(total, qint64(60)); // 2 s at 30 fps: the dialog knew the length
        const QList<QByteArray> lines = fileBytes(path("curves.csv")).trimmed().split('\n');
        QCOMPARE(lines.size(), 1 + 60);
        QVERIFY(lines[0].startsWith("frame,time,found,frontalis-left,"));
        QVERIFY(lines[60].startsWith("59,"));

        // An output that cannot be written: an error naming it, and no file.
        trigger(w, "actionExportCurvesVideo", {path("perf/performance.mkv"), "ann (default)", path("missing/c.csv")});
        QCOMPARE(errors_.size(), 1);
        QVERIFY2(errors_[0].startsWith("Cannot export curves: " + path("missing/c.csv")), qPrintable(errors_[0]));
        QVERIFY(!QFile::exists(path("missing/c.csv")));
        errors_.clear();

        trigger(w, "actionExportCurvesVideo", {path("perf/performance.mkv"), "ann (default)", path("curves.json")});
        const QJsonObject json = QJsonDocument::fromJson(fileBytes(path("curves.json"))).object();
        QCOMPARE(json["frames"].toArray().size(), 60);
    }

    void actorExportImportRoundTrip()
    {
        MainWindow w;
        install(w);
        QVERIFY(w.openProject(path("actor.coart")));
        trigger(w, "actionExportActor", {"ann", path("ann")});
        QVERIFY2(errors_.isEmpty(), qPrintable(errors_.join("\n")));
        QVERIFY(QFile::exists(path("ann.zip")));
        // Into a new project: the tree lists the actor with its model.
        trigger(w, "actionNewProject", {path("other.coart")});
        QVERIFY2(errors_.isEmpty(), qPrintable(errors_.join("\n")));
        trigger(w, "actionImportActor", {path("ann.zip")});
        QVERIFY2(errors_.isEmpty(), qPrintable(errors_.join("\n")));
        QCOMPARE(childNames(w, actorsIndex(w)), QStringList{"ann"});
        QCOMPARE(childNames(w, treeOf(w).index(0, 0, actorsIndex(w))), QStringList{"model default"});
        // Importing it again clashes with the name: an error naming the pack, and the project as it was.
        trigger(w, "actionImportActor", {path("ann.zip")});
        QCOMPARE(errors_.size(), 1);
        QVERIFY2(errors_[0].startsWith("Cannot import actor: "), qPrintable(errors_[0]));
        QVERIFY2(errors_[0].contains(path("ann.zip")) && errors_[0].contains("already an actor \"ann\""),
                 qPrintable(errors_[0]));
        errors_.clear();
        w.closeProject();
        QVERIFY(w.findChild<QLabel*>("welcome")->text().contains("Open a project")); // nothing open again
        QVERIFY(w.openProject(path("other.coart")));
        QCOMPARE(childNames(w, actorsIndex(w)), QStringList{"ann"});
        QCOMPARE(childNames(w, treeOf(w).index(0, 0, actorsIndex(w))), QStringList{"model default"});
    }

    void exportCurvesFromAnImageFolder()
    {
        // The first 4 frames of the performance as PNG files.
        QVERIFY(QDir().mkpath(path("frames")));
        cv::VideoCapture video(path("perf/performance.mkv").toStdString());
        QVERIFY(video.isOpened());
        cv::Mat frame;
        for (int i = 0; i < 4; ++i) {
            QVERIFY(video.read(frame));
            QVERIFY(cv::imwrite(path("frames/%1.png").arg(i, 3, 10, QChar('0')).toStdString(), frame));
        }
        MainWindow w;
        install(w);
        QVERIFY(w.openProject(path("actor.coart")));
        trigger(w, "actionExportCurvesFolder", {path("frames"), "ann (default)", path("frames.csv")});
        QVERIFY2(errors_.isEmpty(), qPrintable(errors_.join("\n")));
        QCOMPARE(fileBytes(path("frames.csv")).trimmed().split('\n').size(), 1 + 4);
    }

    void cancelledCurvesExportWritesNothing()
    {
        MainWindow w;
        install(w);
        QVERIFY(w.openProject(path("actor.coart")));
        cancelAt(w, 5);
        trigger(w, "actionExportCurvesVideo", {path("perf/performance.mkv"), "ann (default)", path("cancel.csv")});
        QVERIFY2(errors_.isEmpty(), qPrintable(errors_.join("\n")));
        QVERIFY(!QFile::exists(path("cancel.csv")));
        QCOMPARE(QDir(dir_.path()).entryList({"*.tmp"}), QStringList());
    }

    void cancelledSaveCopyLeavesNoFile()
    {
        MainWindow w;
        install(w);
        QVERIFY(w.openProject(path("actor.coart")));
        qint64 pages = 0;
        cancelAt(w, 1, &pages);
        trigger(w, "actionSaveCopy", {path("actor-copy.coart")});
        QVERIFY2(errors_.isEmpty(), qPrintable(errors_.join("\n")));
        QVERIFY(pages > 64); // more than one step of the copy: Cancel came half-way
        QVERIFY(!QFile::exists(path("actor-copy.coart")));
        QVERIFY(!QFile::exists(path("actor-copy.coart-wal")));
        QCOMPARE(QString::fromStdString(w.project()->path().string()), path("actor.coart"));
    }

    void readOnlyFileOpensReadOnly()
    {
        // A project file the user may not write. Root (how CI runs) writes through any permission bits, so as root
        // the slot runs again in a child that sees the file's folder as a read-only mount (a private mount
        // namespace, `unshare`), or failing that as the unprivileged user nobody (`setpriv`): the real read-only
        // path either way, never a skip for being root.
        const QString roDir = qEnvironmentVariable("COART_RO_DIR");
        if (roDir.isEmpty() && geteuid() == 0) {
            QVERIFY(QDir().mkpath(path("ro")));
            QVERIFY(QFile::copy(path("fixture-pip.coart"), path("ro/ro.coart")));
            QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
            env.insert("COART_RO_DIR", path("ro"));
            const QString self = QCoreApplication::applicationFilePath();
            const auto runChild = [&](const QString& program, const QStringList& args) {
                QProcess child;
                child.setProcessEnvironment(env);
                child.start(program, args);
                child.waitForFinished(120000);
                const QByteArray out = child.readAllStandardOutput() + child.readAllStandardError();
                const bool ok = child.exitStatus() == QProcess::NormalExit && child.exitCode() == 0 &&
                                out.contains("PASS   : TestStudioFile::readOnlyFileOpensReadOnly()");
                return std::make_pair(ok, out);
            };
            auto [ok, out] = runChild("unshare", {"--mount", "--propagation", "private", "--", "sh", "-c",
                                                  "mount --bind \"$1\" \"$1\" && mount -o remount,bind,ro \"$1\" \"$1\" "
                                                  "&& shift && exec \"$@\"",
                                                  "sh", path("ro"), self, "readOnlyFileOpensReadOnly"});
            if (!ok) {
                // No mount namespace here (no CAP_SYS_ADMIN): the same check as nobody, on a file nobody may read.
                QFile::setPermissions(path("ro/ro.coart"), QFile::ReadOwner | QFile::ReadGroup | QFile::ReadOther);
                QFile::setPermissions(path("ro"), QFile::ReadOwner | QFile::ExeOwner | QFile::ReadGroup |
                                                      QFile::ExeGroup | QFile::ReadOther | QFile::ExeOther);
                QFile::setPermissions(dir_.path(), QFile::ReadOwner | QFile::WriteOwner | QFile::ExeOwner |
                                                       QFile::ExeGroup | QFile::ExeOther);
                const auto second = runChild("setpriv", {"--reuid=65534", "--regid=65534", "--clear-groups", "--",
                                                         self, "readOnlyFileOpensReadOnly"});
                QVERIFY2(second.first, qPrintable("as a read-only mount:\n" + out + "\nas nobody:\n" + second.second));
            }
            return;
        }
        QString file = roDir + "/ro.coart";
        if (roDir.isEmpty()) { // not root: permissions are enough
            file = path("ro.coart");
            QVERIFY(QFile::copy(path("fixture-pip.coart"), file));
            QVERIFY(QFile::setPermissions(file, QFile::ReadOwner | QFile::ReadGroup | QFile::ReadOther));
        }
        QVERIFY(!QFileInfo(file).isWritable());
        MainWindow w;
        install(w);
        QVERIFY2(w.openProject(file), qPrintable(errors_.join("\n")));
        QVERIFY(w.isReadOnly());
        QVERIFY(w.windowTitle().contains("[read-only]"));
        QCOMPARE(characters(w), QStringList{"pip"});
        QVERIFY(!w.findChild<QAction*>("actionImportCharacterPack")->isEnabled());
        QVERIFY(w.findChild<QAction*>("actionExportCharacterPack")->isEnabled());
        QVERIFY(!QFile::exists(file + "-wal")); // nothing written beside it
    }

    void aFileMadeReadOnlyWhileOpenRefusesStepsAndKeepsTheWork()
    {
        // Someone makes the open project read-only (chmod a-w). SQLite would go on writing through the descriptor
        // it opened before, so the studio must stop by itself: every step refused with the file named, no undo or
        // redo, the window saying so — and everything done before still in the file; writable again, it goes on.
        // Root writes through any permission bits, so as root the slot runs again as the user nobody, on a copy of
        // the project nobody owns.
        const QString childFile = qEnvironmentVariable("COART_RO_WHILE_OPEN");
        if (childFile.isEmpty() && geteuid() == 0) {
            const QString folder = path("ro-while-open");
            QVERIFY(QDir().mkpath(folder));
            QVERIFY(QFile::copy(path("fixture-pip.coart"), folder + "/p.coart"));
            for (const QString& f : {folder, folder + "/p.coart"})
                QVERIFY(::chown(f.toLocal8Bit().constData(), 65534, 65534) == 0);
            QVERIFY(QFile::setPermissions(dir_.path(), QFile::ReadOwner | QFile::WriteOwner | QFile::ExeOwner |
                                                           QFile::ExeGroup | QFile::ExeOther));
            QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
            env.insert("COART_RO_WHILE_OPEN", folder + "/p.coart");
            QProcess child;
            child.setProcessEnvironment(env);
            child.start("setpriv", {"--reuid=65534", "--regid=65534", "--clear-groups", "--",
                                    QCoreApplication::applicationFilePath(),
                                    "aFileMadeReadOnlyWhileOpenRefusesStepsAndKeepsTheWork"});
            QVERIFY(child.waitForFinished(120000));
            const QByteArray out = child.readAllStandardOutput() + child.readAllStandardError();
            QVERIFY2(child.exitStatus() == QProcess::NormalExit && child.exitCode() == 0 &&
                         out.contains("PASS   : TestStudioFile::aFileMadeReadOnlyWhileOpenRefusesStepsAndKeepsTheWork()"),
                     out.constData());
            return;
        }
        QString file = childFile;
        if (file.isEmpty()) { // not root: the test's own copy
            file = path("ro-while-open.coart");
            QVERIFY(QFile::copy(path("fixture-pip.coart"), file));
        }
        const auto setWritable = [&](bool writable) {
            QFile::Permissions p = QFile::ReadOwner | QFile::ReadGroup | QFile::ReadOther;
            if (writable)
                p |= QFile::WriteOwner;
            QVERIFY(QFile::setPermissions(file, p));
        };
        MainWindow w;
        install(w);
        QVERIFY2(w.openProject(file), qPrintable(errors_.join("\n")));
        QVERIFY(!w.isReadOnly());
        coart::ui::ProjectDocument& doc = *w.document();
        const long long pip = w.project()->characters().find("pip")->id;
        const int before = w.project()->characters().load(pip).featherPixels;
        const int edited = before + 5;
        QVERIFY(doc.push(new coart::ui::SetFeatherCommand(doc, pip, edited)));
        QAction* undo = w.findChild<QAction*>("actionUndo");
        QAction* importPack = w.findChild<QAction*>("actionImportCharacterPack");
        QVERIFY(undo->isEnabled() && importPack->isEnabled());

        setWritable(false);
        errors_.clear();
        QVERIFY(!doc.push(new coart::ui::SetFeatherCommand(doc, pip, edited + 1))); // the push looks first
        QVERIFY2(doc.lastError().contains(file) && doc.lastError().contains("read-only"), qPrintable(doc.lastError()));
        QVERIFY2(errors_.size() == 2 && errors_.join("\n").contains("Save a Copy"), qPrintable(errors_.join("\n")));
        QCOMPARE(w.project()->characters().load(pip).featherPixels, edited); // nothing written, nothing lost
        QVERIFY(!undo->isEnabled());            // an undo would write the file too
        QVERIFY(!importPack->isEnabled());      // and so would every import
        // The history stays in view, greyed out (not an empty list, as if the step were gone).
        auto* history = w.findChild<QUndoView*>("undoView");
        QVERIFY(history && !history->isEnabled());
        QCOMPARE(history->model()->rowCount(), 2); // "<opened>" and the feather step
        QCOMPARE(history->model()->index(1, 0).data().toString(), doc.undoStack()->text(0));
        QVERIFY(w.windowTitle().contains("[read-only]"));
        QVERIFY(!w.noticeBar()->isHidden() && w.noticeBar()->text().contains("read-only"));
        QCOMPARE(doc.checkFile(), FileCheck::Unchanged); // said once
        QCOMPARE(errors_.size(), 2);

        setWritable(true);
        QCOMPARE(doc.checkFile(), FileCheck::Unchanged);
        QVERIFY(undo->isEnabled() && importPack->isEnabled());
        QVERIFY(history->isEnabled() && history->group());
        QCOMPARE(history->model()->rowCount(), 2);
        QVERIFY(!w.windowTitle().contains("[read-only]"));
        QVERIFY(doc.push(new coart::ui::SetFeatherCommand(doc, pip, edited + 2)));
        QCOMPARE(w.project()->characters().load(pip).featherPixels, edited + 2);
        doc.undoStack()->undo(); // the merged feather step, back to before both edits
        QCOMPARE(w.project()->characters().load(pip).featherPixels, before);
        w.closeProject();
        coart::db::Project reopened = coart::db::Project::open(file.toStdString());
        QCOMPARE(reopened.characters().load(pip).featherPixels, before);
        QCOMPARE(QString::fromStdString(reopened.integrityCheck()), QString("ok"));
    }

    void screenshotCommand()
    {
        // The command the README's picture comes from.
        QProcess p;
        p.start(qEnvironmentVariable("COART_BIN_DIR") + "/coart-studio",
                {"--screenshot", path("shot.png"), path("fixture-pip.coart")});
        QVERIFY(p.waitForFinished(60000));
        QVERIFY2(p.exitCode() == 0, p.readAllStandardError().constData());
        const QImage shot(path("shot.png"));
        // The 960x600 window under a drawn title strip, the File menu beside it.
        QVERIFY(shot.width() > 960 + 100);
        QVERIFY(shot.height() >= 600 + 28);
        QFile garbage(path("shot-garbage.coart"));
        QVERIFY(garbage.open(QIODevice::WriteOnly));
        garbage.write("not a project\n");
        garbage.close();
        p.start(qEnvironmentVariable("COART_BIN_DIR") + "/coart-studio",
                {"--screenshot", path("no.png"), path("shot-garbage.coart")});
        QVERIFY(p.waitForFinished(60000));
        QCOMPARE(p.exitCode(), 1);
        QVERIFY(p.readAllStandardError().contains(path("shot-garbage.coart").toLocal8Bit()));
        QVERIFY(!QFile::exists(path("no.png")));
    }
};

QTEST_MAIN(TestStudioFile)
#include "test_studio_file.moc"
