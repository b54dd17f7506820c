// ui: after every kind of step — a new character, an import, a rename, a delete, their undo and redo, a change
// made by another program — the project tree and the menus show the project as it is, at once (the tree showed
// "Takes" twice after undoing New Character, "0 character(s)" after an import, and Export ▸ Character Video stayed
// greyed until a reopen). The tree model runs under QAbstractItemModelTester throughout. And a step that would
// overwrite an artist's drawings with video crops asks first.
#include "core/io/DataPaths.h"
#include "core/render/CharacterEditing.h"
#include "db/Project.h"
#include "tests/support/CoartProcess.h"
#include "tests/support/ScriptedPrompts.h"
#include "ui/CharacterImports.h"
#include "ui/MainWindow.h"
#include "ui/ProjectDocument.h"
#include "ui/ProjectTree.h"
#include "ui/ProjectTreeModel.h"

#include <QAbstractItemModelTester>
#include <QAction>
#include <QFile>
#include <QSettings>
#include <QTemporaryDir>
#include <QUndoStack>
#include <QtTest>

#include <opencv2/core.hpp>

using coart::ui::MainWindow;
using Group = coart::ui::ProjectTreeModel::Group;
using namespace coart;

namespace {

QString q(const std::string& s) { return QString::fromStdString(s); }

QString pipFolder() { return qEnvironmentVariable("COART_SOURCE_DIR") + "/characters/pip"; }

} // namespace

class TestStudioSteps : public QObject {
    Q_OBJECT
private:
    QTemporaryDir dir_;
    test::ScriptedPrompts prompts_;
    QString path(const QString& name) const { return dir_.filePath(name); }

    /// A copy of the installed example project (pip, a trained actor with its session's clips, a take).
    QString exampleCopy(const QString& name)
    {
        const QString to = path(name);
        QFile::remove(to);
        if (!QFile::copy(q(exampleProjectFile().string()), to))
            return {};
        QFile::setPermissions(to, QFile::ReadOwner | QFile::WriteOwner);
        return to;
    }

    /// The tree, the status and the actions against the project, read from the file itself.
    void checkAgainstProject(MainWindow& w, const char* step)
    {
        const ui::ProjectTreeModel& tree = *w.projectTree()->treeModel();
        const db::Project& p = *w.project();
        const QString where = QString(step) + ": ";
        QCOMPARE(tree.rowCount(), 3); // Actors, Characters, Takes: each once
        QStringList actors, characters, takes;
        for (const auto& a : p.actors().list())
            actors << q(a.name);
        for (const auto& c : p.characters().list())
            characters << q(c.name);
        for (const auto& t : p.takes().list())
            takes << q(t.name);
        const QModelIndex a = tree.groupIndex(Group::Actors), c = tree.groupIndex(Group::Characters),
                          t = tree.groupIndex(Group::Takes);
        QVERIFY2(tree.childNames(a) == actors, qPrintable(where + tree.childNames(a).join(",")));
        QVERIFY2(tree.childNames(c) == characters, qPrintable(where + tree.childNames(c).join(",")));
        QVERIFY2(tree.childNames(t) == takes, qPrintable(where + tree.childNames(t).join(",")));
        QCOMPARE(c.siblingAtColumn(1).data().toString(),
                 QString(characters.size() == 1 ? "%1 character" : "%1 characters").arg(characters.size()));
        QCOMPARE(t.siblingAtColumn(1).data().toString(), QString(takes.size() == 1 ? "%1 take" : "%1 takes").arg(takes.size()));
        // Each actor's models and sessions, each session's clips.
        for (int i = 0; i < actors.size(); ++i) {
            const auto actor = p.actors().list()[std::size_t(i)];
            QStringList want;
            for (const auto& m : p.models().list(actor.id))
                want << "model " + q(m.name);
            for (const auto& s : p.actors().sessions(actor.id))
                want << "session " + q(s.name);
            QVERIFY2(tree.childNames(tree.index(i, 0, a)) == want,
                     qPrintable(where + actors[i] + ": " + tree.childNames(tree.index(i, 0, a)).join(",") + " against " +
                                want.join(",")));
        }
        // Export ▸ Character Video needs a character and a trained actor.
        bool trained = false;
        for (const auto& actor : p.actors().list())
            trained = trained || !p.models().list(actor.id).empty();
        QAction* video = w.findChild<QAction*>("actionExportCharacterVideo");
        QVERIFY(video);
        QVERIFY2(video->isEnabled() == (trained && !characters.isEmpty()), qPrintable(where + "Character Video"));
    }

private slots:
    void initTestCase()
    {
        QVERIFY(dir_.isValid());
        QSettings::setPath(QSettings::NativeFormat, QSettings::UserScope, path("settings"));
        QCoreApplication::setOrganizationName("CoArtTest");
        QCoreApplication::setApplicationName("test_studio_steps");
        QVERIFY2(std::filesystem::exists(exampleProjectFile()), exampleProjectFile().c_str());
        const auto r = test::runCoart({"new", path("pack.coart")});
        QVERIFY2(r.code == 0, r.err.constData());
        const auto i = test::runCoart({"character", "import", path("pack.coart"), pipFolder()});
        QVERIFY2(i.code == 0, i.err.constData());
        const auto n = test::runCoart({"character", "rename", path("pack.coart"), "pip", "pop"});
        QVERIFY2(n.code == 0, n.err.constData());
        const auto e = test::runCoart({"export", path("pack.coart"), "--character", "pop", "--out", path("pop.zip")});
        QVERIFY2(e.code == 0, e.err.constData());
    }

    void init() { prompts_.errors.clear(); }

    void theTreeAndTheMenusFollowEveryStep()
    {
        const QString file = exampleCopy("steps.coart");
        QVERIFY(!file.isEmpty());
        MainWindow w;
        prompts_.install(w);
        w.resize(1280, 800);
        w.show();
        QAbstractItemModelTester tester(w.projectTree()->treeModel(), QAbstractItemModelTester::FailureReportingMode::QtTest);
        QVERIFY(w.openProject(file));
        checkAgainstProject(w, "opened");
        QUndoStack& stack = *w.document()->undoStack();

        prompts_.trigger(w, "actionNewCharacter", {"kit", pipFolder() + "/neutral.svg", ""});
        checkAgainstProject(w, "new character");
        // An empty canvas is the art's own size: the SVG's declared 400x480, not a stretched 512x512.
        const Character kitNew = w.project()->characters().load(w.project()->characters().find("kit")->id);
        QCOMPARE(kitNew.canvas(), cv::Size(400, 480));
        stack.undo();
        checkAgainstProject(w, "new character undone");
        stack.redo();
        checkAgainstProject(w, "new character redone");

        prompts_.trigger(w, "actionImportCharacterPack", {path("pop.zip")});
        QVERIFY2(w.project()->characters().list().size() == 3, qPrintable(prompts_.errors.join("\n")));
        checkAgainstProject(w, "pack imported");
        stack.undo();
        checkAgainstProject(w, "pack import undone");
        stack.redo();
        checkAgainstProject(w, "pack import redone");

        // Rename in the tree, delete from the menu, and a take deleted.
        const long long kit = w.project()->characters().find("kit")->id;
        ui::ProjectTreeModel* tree = w.projectTree()->treeModel();
        QVERIFY(tree->setData(tree->indexOf(db::EntityKind::Character, kit), "kat"));
        checkAgainstProject(w, "renamed");
        w.projectTree()->select(db::EntityKind::Character, kit);
        prompts_.trigger(w, "actionDelete", {"yes"});
        checkAgainstProject(w, "deleted");
        const long long take = w.project()->takes().list().front().id;
        w.projectTree()->select(db::EntityKind::Take, take);
        prompts_.trigger(w, "actionDelete", {"yes"});
        QVERIFY(w.project()->takes().list().empty());
        checkAgainstProject(w, "take deleted");
        while (stack.canUndo()) {
            stack.undo();
            checkAgainstProject(w, qPrintable("undo of " + stack.redoText()));
        }
        QCOMPARE(w.project()->characters().list().size(), std::size_t(1));
        while (stack.canRedo()) {
            stack.redo();
            checkAgainstProject(w, qPrintable("redo of " + stack.undoText()));
        }

        // The characters all go (Character Video greys out), then another program adds one.
        for (const auto& c : w.project()->characters().list()) {
            w.projectTree()->select(db::EntityKind::Character, c.id);
            prompts_.trigger(w, "actionDelete", {"yes"});
        }
        checkAgainstProject(w, "no characters");
        const auto cli = test::runCoart({"character", "import", file, pipFolder()});
        QVERIFY2(cli.code == 0, cli.err.constData());
        QCOMPARE(w.document()->checkFile(), ui::ProjectDocument::FileCheck::ChangedElsewhere);
        checkAgainstProject(w, "changed by another program");
        QVERIFY2(prompts_.errors.isEmpty(), qPrintable(prompts_.errors.join("\n")));
    }

    void extractingOverDrawingsAsksFirst()
    {
        const QString file = exampleCopy("extract.coart");
        QVERIFY(!file.isEmpty());
        MainWindow w;
        prompts_.install(w);
        QVERIFY(w.openProject(file));
        const long long pip = w.project()->characters().find("pip")->id;
        const Character drawn = w.project()->characters().load(pip);
        const QString actor = q(w.project()->actors().list().front().name);
        const auto extract = [&](const QString& answer) {
            QStringList script{actor, "smile", "pip"};
            if (!answer.isNull())
                script << answer;
            prompts_.trigger(w, "actionExtractFromVideo", script);
        };
        const int steps = w.document()->undoStack()->count();

        // Cancel: nothing changes.
        extract(QString(""));
        QCOMPARE(prompts_.asked, (QStringList{"Fill only the empty states", "Replace them"}));
        QCOMPARE(w.document()->undoStack()->count(), steps);
        QCOMPARE(drawnStatesReplaced(drawn, w.project()->characters().load(pip)), 0);

        // Only the empty states: pip has a drawing in every state the smile clip gives, so none changes.
        extract("Fill only the empty states");
        QCOMPARE(w.document()->undoStack()->count(), steps);
        QCOMPARE(drawnStatesReplaced(drawn, w.project()->characters().load(pip)), 0);

        // Replace: the crops take the smile's states, as one step that undo takes back.
        extract("Replace them");
        QCOMPARE(w.document()->undoStack()->count(), steps + 1);
        const int replaced = drawnStatesReplaced(drawn, w.project()->characters().load(pip));
        QVERIFY(replaced > 0);
        w.document()->undoStack()->undo();
        QCOMPARE(drawnStatesReplaced(drawn, w.project()->characters().load(pip)), 0);

        // A state cleared to its placeholder is "empty": fill-only fills that one and keeps every drawing.
        constexpr int kSmileLeft = 9; // zygomaticus-major-left (the template's), in mouth-left
        Character oneEmpty = drawn;
        CharacterRegion& mouth = regionNamed(oneEmpty, "mouth-left");
        QVERIFY(mouth.sample(kSmileLeft, 1));
        setStateSample(mouth, placeholderSample(oneEmpty, mouth, kSmileLeft, 1));
        QVERIFY(ui::storeAsCommand(w, oneEmpty, pip, "clear the smile"));
        extract("Fill only the empty states");
        const Character filled = w.project()->characters().load(pip);
        QCOMPARE(drawnStatesReplaced(oneEmpty, filled), 0); // every drawing kept …
        int fromClip = 0;
        for (const auto& r : filled.regions)
            for (const auto& s : r.samples)
                fromClip += s.provenance.kind == SampleProvenance::Kind::Clip;
        QCOMPARE(fromClip, 1); // … and the one empty state filled from the clip
        QVERIFY2(prompts_.errors.isEmpty(), qPrintable(prompts_.errors.join("\n")));
    }
};

QTEST_MAIN(TestStudioSteps)
#include "test_studio_steps.moc"
