// ui: the character authoring workspace driven as an artist drives it — the Character menu, real drop events
// with file URLs on the state slots, real mouse drags on the region editor, the feather box and the order list
// — on real project files. After every step the database is read back (through a second, read-only
// connection, as a fresh open would), and every command is undone and redone.
#include "core/io/ZipArchive.h"
#include "core/render/AlphaResize.h"
#include "core/render/CharacterEditing.h"
#include "core/render/Compositor.h"
#include "db/Project.h"
#include "db/ProjectEntities.h"
#include "core/io/VideoProbe.h"
#include "core/toy/ToyFixtures.h"
#include "tests/support/ScriptedPrompts.h"
#include "ui/CharacterEditor.h"
#include "ui/DiscretisationEditor.h"
#include "ui/MainWindow.h"
#include "ui/MouthShapesPane.h"
#include "ui/PosePreview.h"
#include "ui/ProjectDocument.h"
#include "ui/ProjectTree.h"
#include "ui/ProjectTreeModel.h"
#include "ui/RegionEditor.h"
#include "ui/RegionView.h"
#include "ui/StateSlot.h"
#include "ui/UnmatchedLayersPanel.h"
#include "ui/commands/CharacterCommands.h"

#include <QComboBox>
#include <QDropEvent>
#include <QFile>
#include <QLabel>
#include <QListWidget>
#include <QMimeData>
#include <QPlainTextEdit>
#include <QScrollArea>
#include <QScrollBar>
#include <QSettings>
#include <QSpinBox>
#include <QStatusBar>
#include <QTemporaryDir>
#include <QUndoStack>
#include <QUrl>
#include <QWheelEvent>
#include <QRegularExpression>
#include <QUrl>
#include <QtTest>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

using coart::ui::MainWindow;
using namespace coart;

namespace {

QByteArray fileBytes(const QString& path)
{
    QFile f(path);
    return f.open(QIODevice::ReadOnly) ? f.readAll() : QByteArray();
}

/// The project file and its write-ahead log: what "the project's bytes" are while it is open.
QByteArray projectBytes(const QString& path) { return fileBytes(path) + "|" + fileBytes(path + "-wal"); }

/// The character as a fresh read-only open of the file sees it.
Character stored(const QString& path, const std::string& name)
{
    const db::Project p = db::Project::open(path.toStdString(), db::Project::Access::ReadOnly);
    const auto info = p.characters().find(name);
    if (!info)
        throw Error("no character " + name);
    return p.characters().load(info->id);
}

bool samePixels(const cv::Mat& a, const cv::Mat& b)
{
    if (a.size() != b.size() || a.type() != b.type())
        return false;
    cv::Mat d;
    cv::absdiff(a, b, d);
    return cv::countNonZero(d.reshape(1)) == 0;
}

/// Sends a real drag-enter and drop of `files` (as file URLs) to `target`; true when the drop was accepted.
bool dropFiles(QWidget* target, const QStringList& files)
{
    QMimeData mime;
    QList<QUrl> urls;
    for (const QString& f : files)
        urls << QUrl::fromLocalFile(f);
    mime.setUrls(urls);
    const QPointF at(target->width() / 2.0, target->height() / 2.0);
    QDragEnterEvent enter(at.toPoint(), Qt::CopyAction, &mime, Qt::LeftButton, Qt::NoModifier);
    QApplication::sendEvent(target, &enter);
    if (!enter.isAccepted())
        return false;
    QDropEvent drop(at, Qt::CopyAction, &mime, Qt::LeftButton, Qt::NoModifier);
    QApplication::sendEvent(target, &drop);
    QCoreApplication::processEvents(); // the editor rebuilds its slots after the drop handler returns
    return drop.isAccepted();
}

const int kSmileLeft = 9; // zygomaticus-major-left, in mouth-left

} // namespace

class TestStudioEdit : public QObject {
    Q_OBJECT
private:
    QTemporaryDir dir_;
    test::ScriptedPrompts prompts_;
    QString neutralPng_, smilePng_, smileSvg_, oddPng_;
    QString path(const QString& name) const { return dir_.filePath(name); }

    /// A window on a new project with a character "kit" made through Character ▸ New Character.
    std::unique_ptr<MainWindow> windowWithCharacter(const QString& file)
    {
        auto w = std::make_unique<MainWindow>();
        prompts_.install(*w);
        w->resize(1400, 850);
        w->show();
        prompts_.trigger(*w, "actionNewProject", {file});
        prompts_.trigger(*w, "actionNewCharacter", {"kit", neutralPng_, "256x256"});
        return w;
    }

    long long kitId(MainWindow& w) { return w.project()->characters().find("kit")->id; }
    ui::DiscretisationEditor* states(MainWindow& w) { return w.characterEditor()->discretisationEditor(); }

    void selectRegion(MainWindow& w, const QString& region)
    {
        w.characterEditor()->regionEditor()->view()->selectRegion(region);
        QCOMPARE(states(w)->region(), region);
    }

private slots:
    void initTestCase()
    {
        QVERIFY(dir_.isValid());
        QSettings::setPath(QSettings::NativeFormat, QSettings::UserScope, path("settings"));
        QCoreApplication::setOrganizationName("CoArtTest");
        QCoreApplication::setApplicationName("test_studio_edit");
        // Art the way an artist hands it over: a 256x256 neutral face, canvas-sized art for a state (PNG and SVG),
        // and a picture of neither the canvas' nor a region's size.
        cv::Mat neutral(256, 256, CV_8UC3);
        for (int y = 0; y < 256; ++y)
            for (int x = 0; x < 256; ++x)
                neutral.at<cv::Vec3b>(y, x) = {uchar(x), uchar(y), uchar(128)};
        cv::circle(neutral, {128, 128}, 100, {200, 170, 150}, cv::FILLED);
        neutralPng_ = path("neutral.png");
        QVERIFY(cv::imwrite(neutralPng_.toStdString(), neutral));
        cv::Mat smile = neutral.clone();
        cv::ellipse(smile, {128, 190}, {60, 25}, 0, 0, 180, {30, 30, 160}, 8);
        smilePng_ = path("smile.png");
        QVERIFY(cv::imwrite(smilePng_.toStdString(), smile));
        smileSvg_ = path("smile.svg");
        QFile svg(smileSvg_);
        QVERIFY(svg.open(QIODevice::WriteOnly));
        svg.write("<svg xmlns='http://www.w3.org/2000/svg' width='256' height='256' viewBox='0 0 256 256'>"
                  "<rect width='256' height='256' fill='#3060c0'/></svg>");
        svg.close();
        oddPng_ = path("odd.png");
        QVERIFY(cv::imwrite(oddPng_.toStdString(), cv::Mat(37, 23, CV_8UC3, cv::Scalar(0, 255, 0))));
    }

    void init() { prompts_.errors.clear(); }

    void newCharacterPlacesTheTemplateAndUndoes()
    {
        const QString file = path("new.coart");
        auto w = windowWithCharacter(file);
        QVERIFY2(prompts_.errors.isEmpty(), qPrintable(prompts_.errors.join("\n")));
        const Character c = stored(file, "kit");
        QCOMPARE(c.canvas(), cv::Size(256, 256));
        QCOMPARE(c.regions.size(), defaultTemplate().regions.size());
        for (const auto& r : c.regions) {
            QVERIFY(cv::countNonZero(r.mask) > 0);
            for (std::size_t i = 0; i < r.muscles.size(); ++i) {
                QCOMPARE(r.states[i], 1); // one state each, holding the neutral face as its placeholder
                QVERIFY(isPlaceholder(c, r, *r.sample(r.muscles[i], 1)));
            }
        }
        // The editor shows it, and the tree lists it.
        QCOMPARE(w->characterEditor()->character(), kitId(*w));
        QCOMPARE(w->projectTree()->treeModel()->childNames(
                     w->projectTree()->treeModel()->groupIndex(ui::ProjectTreeModel::Group::Characters)),
                 QStringList{"kit"});
        const long long id = kitId(*w);
        w->document()->undoStack()->undo();
        QVERIFY(!db::Project::open(file.toStdString(), db::Project::Access::ReadOnly).characters().find("kit"));
        w->document()->undoStack()->redo();
        QCOMPARE(db::Project::open(file.toStdString(), db::Project::Access::ReadOnly).characters().find("kit")->id, id);

        // A name that is taken is refused with a message, and nothing changes.
        const QByteArray before = projectBytes(file);
        prompts_.trigger(*w, "actionNewCharacter", {"kit", neutralPng_, "256x256"});
        QCOMPARE(prompts_.errors.size(), 1);
        QVERIFY(prompts_.errors.first().contains("exists already"));
        QCOMPARE(projectBytes(file), before);

        // A neutral face that cannot be read is said at once, before the canvas size is asked.
        QFile junk(path("junk.png"));
        QVERIFY(junk.open(QIODevice::WriteOnly));
        junk.write("not a png");
        junk.close();
        prompts_.errors.clear();
        prompts_.trigger(*w, "actionNewCharacter", {"kat", path("junk.png")});
        QCOMPARE(prompts_.errors.size(), 1);
        QVERIFY2(prompts_.errors.first().contains("junk.png"), qPrintable(prompts_.errors.first()));
        QCOMPARE(projectBytes(file), before);
    }

    void pngAndSvgDroppedOnSlots()
    {
        const QString file = path("drop.coart");
        auto w = windowWithCharacter(file);
        selectRegion(*w, "mouth-left");
        QVERIFY(dropFiles(states(*w)->slot(kSmileLeft, 1), {smilePng_}));
        QVERIFY2(prompts_.errors.isEmpty(), qPrintable(prompts_.errors.join("\n")));
        Character c = stored(file, "kit");
        const CharacterRegion& r = regionNamed(c, "mouth-left");
        const StateSample* s = r.sample(kSmileLeft, 1);
        QCOMPARE(s->provenance.kind, SampleProvenance::Kind::File);
        QCOMPARE(QString::fromStdString(s->provenance.file), QString("smile.png"));
        // Canvas-sized art is cropped to the region's placement.
        cv::Mat smile;
        cv::cvtColor(cv::imread(smilePng_.toStdString()), smile, cv::COLOR_BGR2BGRA);
        QVERIFY(samePixels(s->image, smile(r.placement)));
        QVERIFY(states(*w)->slot(kSmileLeft, 1)->source().contains("smile.png"));

        // An SVG drawn at the canvas is rendered at the canvas and cropped the same way.
        QVERIFY(w->characterEditor()->discretisationEditor()->addState(kSmileLeft));
        QVERIFY(dropFiles(states(*w)->slot(kSmileLeft, 2), {smileSvg_}));
        c = stored(file, "kit");
        const StateSample* blue = regionNamed(c, "mouth-left").sample(kSmileLeft, 2);
        QCOMPARE(QString::fromStdString(blue->provenance.file), QString("smile.svg"));
        const cv::Vec4b px = blue->image.at<cv::Vec4b>(0, 0);
        QCOMPARE(int(px[0]), 0xc0); // #3060c0 as BGRA
        QCOMPARE(int(px[2]), 0x30);

        // Undo takes back the SVG, the added state and the PNG, one at a time; redo puts them back.
        QUndoStack* stack = w->document()->undoStack();
        stack->undo();
        QVERIFY(isPlaceholder(stored(file, "kit"), regionNamed(stored(file, "kit"), "mouth-left"),
                              *regionNamed(stored(file, "kit"), "mouth-left").sample(kSmileLeft, 2)));
        stack->undo();
        QCOMPARE(regionNamed(stored(file, "kit"), "mouth-left").statesOf(kSmileLeft), 1);
        stack->undo();
        c = stored(file, "kit");
        QVERIFY(isPlaceholder(c, regionNamed(c, "mouth-left"), *regionNamed(c, "mouth-left").sample(kSmileLeft, 1)));
        stack->redo();
        stack->redo();
        stack->redo();
        c = stored(file, "kit");
        QCOMPARE(QString::fromStdString(regionNamed(c, "mouth-left").sample(kSmileLeft, 2)->provenance.file),
                 QString("smile.svg"));
        // What a fresh read-only open shows is what the document shows.
        const Character& shown = w->document()->character(kitId(*w));
        QVERIFY(samePixels(regionNamed(shown, "mouth-left").sample(kSmileLeft, 1)->image,
                           regionNamed(c, "mouth-left").sample(kSmileLeft, 1)->image));
    }

    void artOfAnotherSizeAsksToScale()
    {
        const QString file = path("scale.coart");
        auto w = windowWithCharacter(file);
        selectRegion(*w, "nose");
        const int snarl = 8;
        const QByteArray before = projectBytes(file);
        prompts_.answers = {"no"};
        QVERIFY(dropFiles(states(*w)->slot(snarl, 1), {oddPng_}));
        QVERIFY(prompts_.answers.isEmpty());
        QCOMPARE(projectBytes(file), before); // "no": nothing stored
        prompts_.answers = {"yes"};
        QVERIFY(dropFiles(states(*w)->slot(snarl, 1), {oddPng_}));
        const Character c = stored(file, "kit");
        const CharacterRegion& nose = regionNamed(c, "nose");
        const StateSample* s = nose.sample(snarl, 1);
        QCOMPARE(s->image.size(), nose.placement.size()); // scaled to the placement
        QCOMPARE(int(s->image.at<cv::Vec4b>(nose.placement.height / 2, nose.placement.width / 2)[1]), 255);
    }

    // The Mouth shapes pane (issue 25): a drop on a shape's slot stores the drawing cropped to the mouth area (the
    // mouth regions' union), each drop one undoable step; the title names the basic shapes still missing and says
    // when the character talks; undoing the first drop leaves no mouth shapes at all; clearing is a step too; art of
    // another size asks to scale; a file that is not art is refused naming it, the project unchanged.
    void mouthShapesAreDroppedAndUndone()
    {
        const QString file = path("mouth.coart");
        auto w = windowWithCharacter(file);
        ui::MouthShapesPane* pane = w->characterEditor()->mouthShapesPane();
        QVERIFY(pane->isVisible() && pane->isEnabled());
        QVERIFY(pane->title()->text().contains("missing: A, B, C, D, E, F"));
        // Each slot's tooltip shows the bundled pip's drawing of its shape, for reference: a picture Qt reads.
        for (const MouthShape s : kMouthShapes) {
            const QString tip = pane->slot(s)->toolTip();
            const QRegularExpressionMatch img = QRegularExpression("<img src=\"([^\"]+)\"").match(tip);
            QVERIFY2(img.hasMatch(), qPrintable(tip));
            const QString reference = QUrl(img.captured(1)).toLocalFile();
            QVERIFY2(reference.endsWith(QString("/pip/mouth/%1.svg").arg(QChar(shapeLetter(s)))), qPrintable(reference));
            QVERIFY2(!QImage(reference).isNull(), qPrintable(reference));
        }
        QVERIFY(stored(file, "kit").mouth.area.empty());
        QVERIFY(dropFiles(pane->slot(MouthShape::A), {smilePng_}));
        QVERIFY2(prompts_.errors.isEmpty(), qPrintable(prompts_.errors.join("\n")));
        Character c = stored(file, "kit");
        const cv::Rect area = (regionNamed(c, "mouth-left").placement | regionNamed(c, "mouth-right").placement);
        QCOMPARE(c.mouth.area, area);
        cv::Mat smile;
        cv::cvtColor(cv::imread(smilePng_.toStdString()), smile, cv::COLOR_BGR2BGRA);
        QVERIFY(samePixels(c.mouth.drawings[0].image, smile(area)));
        QCOMPARE(QString::fromStdString(c.mouth.drawings[0].provenance.file), QString("smile.png"));
        QVERIFY(pane->slot(MouthShape::A)->source().contains("smile.png"));
        QVERIFY(pane->title()->text().contains("missing: B, C, D, E, F"));
        for (const MouthShape s : {MouthShape::B, MouthShape::C, MouthShape::D, MouthShape::E, MouthShape::F})
            QVERIFY(dropFiles(pane->slot(s), {smileSvg_}));
        QVERIFY(stored(file, "kit").mouth.talks());
        QVERIFY(pane->title()->text().contains("while the performer speaks"));
        QUndoStack* stack = w->document()->undoStack();
        QCOMPARE(stack->undoText(), QString("Set mouth shape F from smile.svg"));
        // Clear D, then undo it; undo every drop: no mouth shapes, as before the first.
        QVERIFY(pane->clear(MouthShape::D));
        QVERIFY(!stored(file, "kit").mouth.has(MouthShape::D));
        QVERIFY(!pane->clear(MouthShape::D)); // already empty: no step
        stack->undo();
        QVERIFY(stored(file, "kit").mouth.has(MouthShape::D));
        for (int i = 0; i < 6; ++i)
            stack->undo();
        c = stored(file, "kit");
        QVERIFY(c.mouth.area.empty() && c.mouth.empty());
        QVERIFY(pane->title()->text().contains("missing: A, B"));
        stack->redo();
        QVERIFY(samePixels(stored(file, "kit").mouth.drawings[0].image, smile(area)));
        // Another size asks; "no" stores nothing. Not art: refused, naming the file.
        QByteArray before = projectBytes(file);
        prompts_.answers = {"no"};
        QVERIFY(!pane->dropFiles(MouthShape::G, {oddPng_}));
        QVERIFY(prompts_.answers.isEmpty());
        QCOMPARE(projectBytes(file), before);
        const QString text = path("words.png");
        QFile f(text);
        QVERIFY(f.open(QIODevice::WriteOnly));
        f.write("not a picture");
        f.close();
        QVERIFY(!pane->dropFiles(MouthShape::G, {text}));
        QCOMPARE(prompts_.errors.size(), 1);
        QVERIFY2(prompts_.errors.first().contains("words.png"), qPrintable(prompts_.errors.first()));
        QCOMPARE(projectBytes(file), before);
    }

    void badFilesAreRefusedAndChangeNothing()
    {
        const QString file = path("bad.coart");
        auto w = windowWithCharacter(file);
        selectRegion(*w, "chin");
        const QString corrupt = path("corrupt.png"), text = path("notes.png"), huge = path("huge.png");
        {
            QByteArray png = fileBytes(smilePng_);
            png.truncate(png.size() / 3);
            QFile f(corrupt);
            QVERIFY(f.open(QIODevice::WriteOnly));
            f.write(png);
        }
        {
            QFile f(text);
            QVERIFY(f.open(QIODevice::WriteOnly));
            f.write("this is not a picture\n");
        }
        {
            // A 20,000 x 20,000 PNG (compressed to a few hundred kB): refused from its header, never decoded.
            cv::Mat1b big(20000, 20000, uchar(0));
            QVERIFY(cv::imwrite(huge.toStdString(), big, {cv::IMWRITE_PNG_COMPRESSION, 9}));
        }
        const QByteArray before = projectBytes(file);
        for (const QString& bad : {corrupt, text, huge}) {
            prompts_.errors.clear();
            dropFiles(states(*w)->slot(15, 1), {bad});
            QCOMPARE(prompts_.errors.size(), 1);
            QVERIFY2(prompts_.errors.first().contains(QFileInfo(bad).fileName()), qPrintable(prompts_.errors.first()));
            QCOMPARE(projectBytes(file), before);
        }
        QVERIFY(prompts_.errors.first().contains("20000x20000"));
        // One bad file among good ones refuses the whole drop.
        prompts_.errors.clear();
        dropFiles(states(*w)->slot(15, 1), {smilePng_, text});
        QCOMPARE(prompts_.errors.size(), 1);
        QCOMPARE(projectBytes(file), before);
        QCOMPARE(w->document()->undoStack()->count(), 1); // just the new character
    }

    void severalFilesFillARowInNameOrder()
    {
        const QString file = path("row.coart");
        auto w = windowWithCharacter(file);
        selectRegion(*w, "mouth-left");
        const QStringList names{"c.png", "a.png", "b.png"};
        QStringList files;
        for (int i = 0; i < names.size(); ++i) {
            files << path(names[i]);
            QVERIFY(cv::imwrite(files.last().toStdString(), cv::Mat(256, 256, CV_8UC3, cv::Scalar(10.0 * i, 0, 0))));
        }
        // Dropped on the muscle's label: slots 1.. in name order, states added as needed.
        auto* row = states(*w)->findChild<QWidget*>(QString("row-%1").arg(kSmileLeft));
        QVERIFY(row);
        QVERIFY(dropFiles(row, files));
        const Character c = stored(file, "kit");
        const CharacterRegion& r = regionNamed(c, "mouth-left");
        QCOMPARE(r.statesOf(kSmileLeft), 3);
        QCOMPARE(QString::fromStdString(r.sample(kSmileLeft, 1)->provenance.file), QString("a.png"));
        QCOMPARE(QString::fromStdString(r.sample(kSmileLeft, 2)->provenance.file), QString("b.png"));
        QCOMPARE(QString::fromStdString(r.sample(kSmileLeft, 3)->provenance.file), QString("c.png"));
        QCOMPARE(int(r.sample(kSmileLeft, 1)->image.at<cv::Vec4b>(0, 0)[0]), 10); // a.png was written second
        w->document()->undoStack()->undo();
        QCOMPARE(regionNamed(stored(file, "kit"), "mouth-left").statesOf(kSmileLeft), 1);
    }

    void removingAStateIsUndoneWithItsSample()
    {
        const QString file = path("states.coart");
        auto w = windowWithCharacter(file);
        selectRegion(*w, "mouth-left");
        QVERIFY(states(*w)->addState(kSmileLeft));
        QVERIFY(dropFiles(states(*w)->slot(kSmileLeft, 2), {smilePng_}));
        QCOMPARE(regionNamed(stored(file, "kit"), "mouth-left").statesOf(kSmileLeft), 2);
        QVERIFY(states(*w)->removeState(kSmileLeft));
        QCOMPARE(regionNamed(stored(file, "kit"), "mouth-left").statesOf(kSmileLeft), 1);
        QVERIFY(!states(*w)->slot(kSmileLeft, 2));
        // The last state cannot go: refused with a message, nothing changes.
        const QByteArray before = projectBytes(file);
        const int commands = w->document()->undoStack()->count();
        QVERIFY(!states(*w)->removeState(kSmileLeft));
        QVERIFY(w->document()->lastError().contains("at least one state"));
        QCOMPARE(w->document()->undoStack()->count(), commands);
        QCOMPARE(projectBytes(file), before);
        w->document()->undoStack()->undo();
        const Character c = stored(file, "kit");
        QCOMPARE(regionNamed(c, "mouth-left").statesOf(kSmileLeft), 2);
        QCOMPARE(QString::fromStdString(regionNamed(c, "mouth-left").sample(kSmileLeft, 2)->provenance.file),
                 QString("smile.png"));
    }

    void regionDraggedWithTheMouse()
    {
        const QString file = path("drag.coart");
        auto w = windowWithCharacter(file);
        ui::RegionView* view = w->characterEditor()->regionEditor()->view();
        const cv::Rect start = regionNamed(stored(file, "kit"), "nose").placement;
        const QPoint centre = view->mapFromScene(QPointF(start.x + start.width / 2.0, start.y + start.height / 2.0));
        QTest::mouseClick(view->viewport(), Qt::LeftButton, {}, centre);
        QCOMPARE(view->selectedRegion(), QString("nose"));
        QCOMPARE(w->characterEditor()->regionEditor()->orderList()->currentItem()->text(), QString("nose"));
        const int commands = w->document()->undoStack()->count();
        // One drag of 20 canvas pixels right and 10 down, in four moves. The view is zoomed to fit its pane (0.9
        // in this window); at a zoom of at least 0.5 a mouse position's rounding moves the region by <= 1 pixel.
        QVERIFY2(view->transform().m11() >= 0.5, qPrintable(QString::number(view->transform().m11())));
        const QPointF from = view->mapToScene(centre);
        QTest::mousePress(view->viewport(), Qt::LeftButton, {}, centre);
        for (int i = 1; i <= 4; ++i)
            QTest::mouseMove(view->viewport(), view->mapFromScene(from + QPointF(5 * i, 2.5 * i)));
        QTest::mouseRelease(view->viewport(), Qt::LeftButton, {}, view->mapFromScene(from + QPointF(20, 10)));
        const cv::Rect moved = regionNamed(stored(file, "kit"), "nose").placement;
        QVERIFY2(std::abs(moved.x - start.x - 20) <= 1 && std::abs(moved.y - start.y - 10) <= 1,
                 qPrintable(QString("%1,%2 -> %3,%4").arg(start.x).arg(start.y).arg(moved.x).arg(moved.y)));
        QCOMPARE(moved.size(), start.size());
        QCOMPARE(w->document()->undoStack()->count(), commands + 1); // the four moves merged into one step
        w->document()->undoStack()->undo();
        QCOMPARE(regionNamed(stored(file, "kit"), "nose").placement, start);
    }

    /// Drags the bottom-right corner of `region` 16 canvas pixels out, in two moves, holding `modifiers`.
    void dragCornerOut(MainWindow& w, const CharacterRegion& region, Qt::KeyboardModifiers modifiers)
    {
        ui::RegionView* view = w.characterEditor()->regionEditor()->view();
        const QPointF br(region.placement.br().x, region.placement.br().y);
        QTest::mousePress(view->viewport(), Qt::LeftButton, modifiers, view->mapFromScene(br));
        QTest::mouseMove(view->viewport(), view->mapFromScene(br + QPointF(8, 8)));
        QTest::mouseMove(view->viewport(), view->mapFromScene(br + QPointF(16, 16)));
        QTest::mouseRelease(view->viewport(), Qt::LeftButton, modifiers, view->mapFromScene(br + QPointF(16, 16)));
    }

    void resizeKeepsTheArtInPlaceAndUndoRestoresIt()
    {
        const QString file = path("resize.coart");
        auto w = windowWithCharacter(file);
        selectRegion(*w, "mouth-left");
        QVERIFY(dropFiles(states(*w)->slot(kSmileLeft, 1), {smilePng_}));
        const Character before = stored(file, "kit");
        const CharacterRegion& r0 = regionNamed(before, "mouth-left");
        QVERIFY(!w->characterEditor()->regionEditor()->view()->scaleArt()); // the default: the box alone
        dragCornerOut(*w, r0, Qt::NoModifier);
        const Character after = stored(file, "kit");
        const CharacterRegion& r1 = regionNamed(after, "mouth-left");
        QCOMPARE(r1.placement.tl(), r0.placement.tl());
        QVERIFY(std::abs(r1.placement.width - r0.placement.width - 16) <= 1);
        QCOMPARE(r1.sample(kSmileLeft, 1)->image.size(), r1.placement.size());
        QCOMPARE(r1.mask.size(), r1.placement.size());
        // The drawing and the mask are where they were on the canvas, pixel for pixel (a scaled drawing no longer
        // met its neighbour region's at the seam); where the box grew, the neutral face and no mask.
        const cv::Rect old(cv::Point(0, 0), r0.placement.size());
        QVERIFY(samePixels(r1.sample(kSmileLeft, 1)->image(old), r0.sample(kSmileLeft, 1)->image));
        QVERIFY(samePixels(r1.mask(old), r0.mask));
        QCOMPARE(cv::countNonZero(r1.mask), cv::countNonZero(r0.mask));
        const cv::Rect grown(r0.placement.width, 0, r1.placement.width - r0.placement.width, r1.placement.height);
        QVERIFY(samePixels(r1.sample(kSmileLeft, 1)->image(grown), after.neutral(grown + r1.placement.tl())));
        QCOMPARE(w->document()->undoStack()->undoText(), QString("Resize region mouth-left"));
        w->document()->undoStack()->undo();
        const Character undone = stored(file, "kit");
        QVERIFY(samePixels(regionNamed(undone, "mouth-left").sample(kSmileLeft, 1)->image, r0.sample(kSmileLeft, 1)->image));
        QVERIFY(samePixels(regionNamed(undone, "mouth-left").mask, r0.mask));
    }

    void scaleArtScalesTheDrawingsWithTheBox()
    {
        const QString file = path("scale-art.coart");
        auto w = windowWithCharacter(file);
        selectRegion(*w, "mouth-left");
        QVERIFY(dropFiles(states(*w)->slot(kSmileLeft, 1), {smilePng_}));
        const CharacterRegion r0 = regionNamed(stored(file, "kit"), "mouth-left");
        // Shift inverts the tool bar's setting for one drag: the art is scaled with the box.
        dragCornerOut(*w, r0, Qt::ShiftModifier);
        const CharacterRegion r1 = regionNamed(stored(file, "kit"), "mouth-left");
        QVERIFY(r1.placement.width > r0.placement.width);
        QVERIFY(samePixels(r1.sample(kSmileLeft, 1)->image, resizeArt(r0.sample(kSmileLeft, 1)->image, r1.placement.size())));
        QCOMPARE(w->document()->undoStack()->undoText(), QString("Scale region mouth-left and its art"));
        w->document()->undoStack()->undo();
        // The tool bar's "Scale art" makes it the rule; Shift then keeps the art in place.
        QAction* scale = w->characterEditor()->regionEditor()->findChild<QAction*>("scaleArt");
        QVERIFY(scale);
        scale->trigger();
        QVERIFY(w->characterEditor()->regionEditor()->view()->scaleArt());
        dragCornerOut(*w, r0, Qt::NoModifier);
        QCOMPARE(w->document()->undoStack()->undoText(), QString("Scale region mouth-left and its art"));
        w->document()->undoStack()->undo();
        dragCornerOut(*w, r0, Qt::ShiftModifier);
        QCOMPARE(w->document()->undoStack()->undoText(), QString("Resize region mouth-left"));
    }

    // The Mouth area tool (issue 25: the mouth area is editable as regions are): a drag inside moves the area with
    // its drawings and mask, pixel for pixel, as one merged step; a corner drag resizes it keeping the drawings in
    // place on the canvas, or, with Shift, scaling them; each undoes to exactly the area before.
    void mouthAreaMovedAndResizedWithTheMouse()
    {
        const QString file = path("mouth-area.coart");
        auto w = windowWithCharacter(file);
        ui::MouthShapesPane* pane = w->characterEditor()->mouthShapesPane();
        QVERIFY(dropFiles(pane->slot(MouthShape::A), {smilePng_}));
        QVERIFY(dropFiles(pane->slot(MouthShape::D), {smilePng_}));
        const MouthShapes m0 = stored(file, "kit").mouth;
        QVERIFY(!m0.area.empty());
        ui::RegionView* view = w->characterEditor()->regionEditor()->view();
        QAction* tool = w->characterEditor()->regionEditor()->findChild<QAction*>("toolMouthArea");
        QVERIFY(tool);
        tool->trigger();
        const int commands = w->document()->undoStack()->count();
        const QPointF centre(m0.area.x + m0.area.width / 2.0, m0.area.y + m0.area.height / 2.0);
        QTest::mousePress(view->viewport(), Qt::LeftButton, {}, view->mapFromScene(centre));
        for (int i = 1; i <= 4; ++i)
            QTest::mouseMove(view->viewport(), view->mapFromScene(centre + QPointF(-3 * i, -2 * i)));
        QTest::mouseRelease(view->viewport(), Qt::LeftButton, {}, view->mapFromScene(centre + QPointF(-12, -8)));
        const MouthShapes m1 = stored(file, "kit").mouth;
        QVERIFY2(std::abs(m1.area.x - m0.area.x + 12) <= 1 && std::abs(m1.area.y - m0.area.y + 8) <= 1,
                 qPrintable(QString("%1,%2 -> %3,%4").arg(m0.area.x).arg(m0.area.y).arg(m1.area.x).arg(m1.area.y)));
        QCOMPARE(m1.area.size(), m0.area.size());
        QVERIFY(samePixels(m1.drawings[0].image, m0.drawings[0].image)); // the drawings went with it
        QVERIFY(samePixels(m1.drawings[3].image, m0.drawings[3].image));
        QVERIFY(samePixels(m1.mask, m0.mask));
        QCOMPARE(w->document()->undoStack()->count(), commands + 1);
        QCOMPARE(w->document()->undoStack()->undoText(), QString("Move the mouth area"));
        w->document()->undoStack()->undo();
        QCOMPARE(stored(file, "kit").mouth.area, m0.area);

        // The bottom-right corner 16 pixels out: the drawings stay where they were, the neutral face in the growth.
        const QPointF br(m0.area.br().x, m0.area.br().y);
        const auto dragCorner = [&](Qt::KeyboardModifiers modifiers) {
            QTest::mousePress(view->viewport(), Qt::LeftButton, modifiers, view->mapFromScene(br));
            QTest::mouseMove(view->viewport(), view->mapFromScene(br + QPointF(8, 8)));
            QTest::mouseMove(view->viewport(), view->mapFromScene(br + QPointF(16, 16)));
            QTest::mouseRelease(view->viewport(), Qt::LeftButton, modifiers, view->mapFromScene(br + QPointF(16, 16)));
        };
        dragCorner(Qt::NoModifier);
        const Character kept = stored(file, "kit");
        const MouthShapes& m2 = kept.mouth;
        QCOMPARE(m2.area.tl(), m0.area.tl());
        QVERIFY(m2.area.width > m0.area.width && m2.area.height > m0.area.height);
        QCOMPARE(m2.drawings[0].image.size(), m2.area.size());
        QCOMPARE(m2.mask.size(), m2.area.size());
        const cv::Rect old({0, 0}, m0.area.size());
        QVERIFY(samePixels(m2.drawings[0].image(old), m0.drawings[0].image));
        QVERIFY(samePixels(m2.mask(old), m0.mask));
        QCOMPARE(cv::countNonZero(m2.mask), cv::countNonZero(m0.mask));
        const cv::Rect grown(m0.area.width, 0, m2.area.width - m0.area.width, m2.area.height);
        QVERIFY(samePixels(m2.drawings[0].image(grown), kept.neutral(grown + m2.area.tl())));
        QCOMPARE(w->document()->undoStack()->undoText(), QString("Resize the mouth area"));
        w->document()->undoStack()->undo();
        // With Shift, the drawings are scaled with the area.
        dragCorner(Qt::ShiftModifier);
        const MouthShapes m3 = stored(file, "kit").mouth;
        QVERIFY(m3.area.width > m0.area.width);
        QVERIFY(samePixels(m3.drawings[3].image, resizeArt(m0.drawings[3].image, m3.area.size())));
        QCOMPARE(w->document()->undoStack()->undoText(), QString("Resize the mouth area and scale its drawings"));
        w->document()->undoStack()->undo();
        const MouthShapes back = stored(file, "kit").mouth;
        QCOMPARE(back.area, m0.area);
        QVERIFY(samePixels(back.drawings[3].image, m0.drawings[3].image));
        QVERIFY(prompts_.errors.isEmpty());
    }

    void undoAndRedoShowWhatTheyChanged()
    {
        const QString file = path("revisit.coart");
        auto w = windowWithCharacter(file);
        selectRegion(*w, "mouth-left");
        QVERIFY(dropFiles(states(*w)->slot(kSmileLeft, 1), {smilePng_}));
        selectRegion(*w, "chin");
        QCOMPARE(states(*w)->region(), QString("chin"));
        // Undoing the mouth's step shows the mouth's states, as Tiled and Krita select what a step changed.
        w->document()->undoStack()->undo();
        QCOMPARE(w->characterEditor()->regionEditor()->view()->selectedRegion(), QString("mouth-left"));
        QCOMPARE(states(*w)->region(), QString("mouth-left"));
        selectRegion(*w, "nose");
        w->document()->undoStack()->redo();
        QCOMPARE(states(*w)->region(), QString("mouth-left"));
        // Another character's step: the editor switches to that character.
        prompts_.trigger(*w, "actionNewCharacter", {"kat", neutralPng_, ""});
        QCOMPARE(w->characterEditor()->character(), w->project()->characters().find("kat")->id);
        w->document()->undoStack()->undo(); // kat goes
        w->document()->undoStack()->undo(); // kit's smile goes: kit is shown again, at the mouth
        QCOMPARE(w->characterEditor()->character(), kitId(*w));
        QCOMPARE(states(*w)->region(), QString("mouth-left"));
        QCOMPARE(*w->projectTree()->currentEntity(), std::pair(db::EntityKind::Character, kitId(*w)));
    }

    void theWheelScrollsThePosePanel()
    {
        const QString file = path("wheel.coart");
        auto w = windowWithCharacter(file);
        ui::PosePreview* preview = w->characterEditor()->posePreview();
        auto* scroll = preview->findChild<QScrollArea*>();
        QVERIFY(scroll);
        QVERIFY(scroll->verticalScrollBar()->maximum() > 0); // nine regions do not fit: the panel scrolls
        // The first region's state box, at the top of the panel: the wheel scrolls down from there.
        const QString first = QString::fromStdString(stored(file, "kit").regions.front().name);
        auto* picker = preview->findChild<QComboBox*>("state-" + first);
        QVERIFY(picker);
        QCOMPARE(scroll->verticalScrollBar()->value(), 0);
        const int index = picker->currentIndex();
        const int position = scroll->verticalScrollBar()->value();
        const QPoint at(picker->width() / 2, picker->height() / 2);
        QWheelEvent wheel(at, picker->mapToGlobal(at), {}, {0, -120}, Qt::NoButton, Qt::NoModifier, Qt::NoScrollPhase,
                          false);
        QApplication::sendEvent(picker, &wheel);
        QCOMPARE(picker->currentIndex(), index);                    // the state under the cursor did not change …
        QVERIFY(scroll->verticalScrollBar()->value() != position); // … the panel scrolled
        // Once clicked (focused), the box takes the wheel as any combo box does.
        w->activateWindow();
        QVERIFY(QTest::qWaitForWindowActive(w.get()));
        picker->setFocus();
        QVERIFY(picker->hasFocus());
        QWheelEvent again(at, picker->mapToGlobal(at), {}, {0, -120}, Qt::NoButton, Qt::NoModifier, Qt::NoScrollPhase,
                          false);
        QApplication::sendEvent(picker, &again);
        QVERIFY(picker->currentIndex() != index);
    }

    void maskVerticesAndPaint()
    {
        const QString file = path("mask.coart");
        auto w = windowWithCharacter(file);
        ui::RegionView* view = w->characterEditor()->regionEditor()->view();
        selectRegion(*w, "chin");
        const cv::Mat1b mask0 = regionNamed(stored(file, "kit"), "chin").mask.clone();
        const cv::Rect pl = regionNamed(stored(file, "kit"), "chin").placement;
        // Vertices: drag the first vertex of the outline 6 canvas pixels inwards.
        view->setTool(ui::RegionView::Tool::Vertices);
        const auto outline = view->selectedOutline();
        QVERIFY(outline.size() >= 3);
        const QPoint v = view->mapFromScene(QPointF(outline[0].x + 0.5, outline[0].y + 0.5));
        const cv::Point inward = cv::Point(pl.x + pl.width / 2, pl.y + pl.height / 2) - outline[0];
        const double len = std::hypot(inward.x, inward.y);
        const QPoint to = view->mapFromScene(QPointF(outline[0].x + 0.5 + 6 * inward.x / len, outline[0].y + 0.5 + 6 * inward.y / len));
        QTest::mousePress(view->viewport(), Qt::LeftButton, {}, v);
        QTest::mouseMove(view->viewport(), (v + to) / 2);
        QTest::mouseMove(view->viewport(), to);
        QTest::mouseRelease(view->viewport(), Qt::LeftButton, {}, to);
        const cv::Mat1b mask1 = regionNamed(stored(file, "kit"), "chin").mask.clone();
        QVERIFY(cv::countNonZero(mask1) < cv::countNonZero(mask0)); // the vertex went in: the mask shrank
        // Paint: a stroke across the whole placement fills a band of it.
        view->setTool(ui::RegionView::Tool::Erase);
        const QPoint a = view->mapFromScene(QPointF(pl.x + 1, pl.y + pl.height / 2.0));
        const QPoint b = view->mapFromScene(QPointF(pl.br().x - 2, pl.y + pl.height / 2.0));
        QTest::mousePress(view->viewport(), Qt::LeftButton, {}, a);
        QTest::mouseMove(view->viewport(), (a + b) / 2);
        QTest::mouseMove(view->viewport(), b);
        QTest::mouseRelease(view->viewport(), Qt::LeftButton, {}, b);
        const cv::Mat1b mask2 = regionNamed(stored(file, "kit"), "chin").mask.clone();
        QCOMPARE(int(mask2(pl.height / 2, pl.width / 2)), 0); // erased through the middle
        QVERIFY(cv::countNonZero(mask2) < cv::countNonZero(mask1));
        QUndoStack* stack = w->document()->undoStack();
        stack->undo();
        QVERIFY(samePixels(regionNamed(stored(file, "kit"), "chin").mask, mask1));
        stack->undo();
        QVERIFY(samePixels(regionNamed(stored(file, "kit"), "chin").mask, mask0));
    }

    void featherEditsMergeAndOrderIsDragged()
    {
        const QString file = path("feather.coart");
        auto w = windowWithCharacter(file);
        QSpinBox* feather = w->characterEditor()->regionEditor()->featherBox();
        QCOMPARE(feather->value(), 10);
        const int commands = w->document()->undoStack()->count();
        for (int v : {11, 12, 13, 14})
            feather->setValue(v);
        QCOMPARE(stored(file, "kit").featherPixels, 14);
        QCOMPARE(w->document()->undoStack()->count(), commands + 1); // the slider's steps are one command
        w->document()->undoStack()->undo();
        QCOMPARE(stored(file, "kit").featherPixels, 10);
        QCOMPARE(feather->value(), 10);

        // The order list: the first region moved to the end (as a drag in the list does).
        QListWidget* order = w->characterEditor()->regionEditor()->orderList();
        const QString first = order->item(0)->text();
        QVERIFY(order->model()->moveRow({}, 0, {}, order->count()));
        QCoreApplication::processEvents();
        const Character c = stored(file, "kit");
        QCOMPARE(QString::fromStdString(c.regions.back().name), first);
        w->document()->undoStack()->undo();
        QCOMPARE(QString::fromStdString(stored(file, "kit").regions.front().name), first);
        QCOMPARE(order->item(0)->text(), first);
    }

    void renameAndDeleteAreUndoneWithTheirIds()
    {
        const QString file = path("entities.coart");
        auto w = windowWithCharacter(file);
        // An actor with a session, a clip and a trained model, and a take that refers to the model — written by
        // another program (the studio's views cannot write the project: only its commands can).
        db::Project p = db::Project::open(file.toStdString());
        const long long actor = p.actors().add("ann");
        const long long session = p.actors().addSession(actor, "s1");
        const auto video = std::filesystem::path(path("clip.mkv").toStdString());
        testing::writeToyVideo(video, 6);
        const long long clip = p.clips().import(session, "smile", "smile", video, coart::probeVideo(video));
        const long long model = p.models().save(actor, "default", testing::toyActorModel("ann"));
        db::Take take;
        take.name = "t1";
        take.model = model;
        take.muscles = static_cast<int>(defaultTemplate().muscles.size());
        take.frames = {{0.0, std::vector<double>(defaultTemplate().muscles.size(), 0.5)}};
        p.takes().save(take);
        QCOMPARE(w->document()->checkFile(), ui::ProjectDocument::FileCheck::ChangedElsewhere);
        ui::ProjectTreeModel* tree = w->projectTree()->treeModel();
        const QModelIndex actors = tree->groupIndex(ui::ProjectTreeModel::Group::Actors);
        QCOMPARE(tree->childNames(actors), QStringList{"ann"});
        QCOMPARE(tree->childNames(tree->index(0, 0, actors)), (QStringList{"model default", "session s1"}));

        // Rename in place (what editing the tree's item does); the index survives: the tree is not rebuilt.
        const QPersistentModelIndex kit = tree->indexOf(db::EntityKind::Character, kitId(*w));
        QVERIFY(tree->setData(kit, "kat"));
        QVERIFY(kit.isValid());
        QCOMPARE(kit.data().toString(), QString("kat"));
        QVERIFY(stored(file, "kat").regions.size() > 0);
        w->document()->undoStack()->undo();
        QCOMPARE(kit.data().toString(), QString("kit"));
        // A taken name is refused.
        QVERIFY(!tree->setData(tree->index(0, 0, actors), ""));

        const auto dump = [&] {
            QStringList rows;
            db::Project ro = db::Project::open(file.toStdString(), db::Project::Access::ReadOnly);
            for (const auto& a : ro.actors().list())
                rows << QString("actor %1 %2").arg(a.id).arg(QString::fromStdString(a.name));
            for (const auto& c : ro.clips().listAll())
                rows << QString("clip %1 %2 %3").arg(c.id).arg(QString::fromStdString(c.name)).arg(ro.clips().media(c.id).size());
            for (const auto& m : ro.models().list(actor))
                rows << QString("model %1 %2").arg(m.id).arg(QString::fromStdString(m.name));
            for (const auto& t : ro.takes().list())
                rows << QString("take %1 model %2").arg(t.id).arg(t.model);
            return rows;
        };
        const QStringList before = dump();
        QVERIFY(before.contains(QString("take 1 model %1").arg(model)));
        w->projectTree()->select(db::EntityKind::Actor, actor);
        prompts_.trigger(*w, "actionDelete", {"no"});
        QCOMPARE(dump(), before);
        prompts_.trigger(*w, "actionDelete", {"yes"});
        QCOMPARE(dump(), QStringList{"take 1 model 0"}); // the take's reference to the model is cleared
        QCOMPARE(tree->childNames(actors), QStringList{});
        w->document()->undoStack()->undo();
        QCOMPARE(dump(), before); // the same ids, the media, and the take's reference
        QCOMPARE(tree->childNames(actors), QStringList{"ann"});
        QVERIFY(clip > 0);
    }

    void layeredFileImportedFromTheMenu()
    {
        const QString file = path("layered.coart");
        auto w = windowWithCharacter(file);
        // An OpenRaster file as Krita writes one: mimetype, stack.xml, PNG layers (docs/layered-art.md's names),
        // the bottom one named `bottom`.
        const auto writeOra = [&](const QString& ora, const std::string& bottom) {
            const auto png = [](const std::string& f) {
                std::vector<std::uint8_t> out;
                cv::imencode(".png", cv::imread(f, cv::IMREAD_UNCHANGED), out);
                return out;
            };
            ZipWriter zip(ora.toStdString());
            const std::string mime = "image/openraster";
            zip.add("mimetype", {mime.begin(), mime.end()}, false);
            const std::string stack =
                "<?xml version='1.0' encoding='UTF-8'?><image w='256' h='256'><stack>"
                "<layer name='doodle' src='data/doodle.png' x='0' y='0'/>"
                "<layer name='mouth-left/zygomaticus-major-left/2' src='data/smile.png' x='0' y='0'/>"
                "<layer name='" + bottom + "' src='data/neutral.png' x='0' y='0'/></stack></image>";
            zip.add("stack.xml", {stack.begin(), stack.end()}, true);
            zip.add("data/neutral.png", png(neutralPng_.toStdString()), false);
            zip.add("data/smile.png", png(smilePng_.toStdString()), false);
            zip.add("data/doodle.png", png(oddPng_.toStdString()), false);
            zip.close();
        };
        const QString ora = path("face.ora");
        writeOra(ora, "neutral");
        prompts_.trigger(*w, "actionImportLayered", {ora, "New character", "layered"});
        QVERIFY2(prompts_.errors.isEmpty(), qPrintable(prompts_.errors.join("\n")));
        const Character c = stored(file, "layered");
        const CharacterRegion& r = regionNamed(c, "mouth-left");
        QCOMPARE(r.statesOf(kSmileLeft), 2); // as many states as the highest K; state 1 keeps its placeholder
        QVERIFY(isPlaceholder(c, r, *r.sample(kSmileLeft, 1)));
        cv::Mat smile;
        cv::cvtColor(cv::imread(smilePng_.toStdString()), smile, cv::COLOR_BGR2BGRA);
        QVERIFY(samePixels(r.sample(kSmileLeft, 2)->image, smile(r.placement)));
        QVERIFY(w->logView()->toPlainText().contains("unmatched layer \"doodle\""));
        QCOMPARE(w->characterEditor()->character(), w->project()->characters().find("layered")->id);
        // The unmatched layer is in a panel, shown, as a thumbnail that drags as a file onto a state slot.
        ui::UnmatchedLayersPanel* panel = w->unmatchedLayers();
        QVERIFY(panel->isVisible());
        QCOMPARE(panel->list()->count(), 1);
        QCOMPARE(panel->list()->item(0)->text(), QString("doodle"));
        QVERIFY(!panel->list()->item(0)->icon().isNull());
        std::unique_ptr<QMimeData> dragged(panel->list()->model()->mimeData({panel->list()->model()->index(0, 0)}));
        QVERIFY(dragged && dragged->hasUrls());
        const QStringList layerFiles{dragged->urls().front().toLocalFile()};
        selectRegion(*w, "mouth-left");
        QVERIFY(dropFiles(states(*w)->slot(kSmileLeft, 1), layerFiles));
        const Character afterDrop = stored(file, "layered");
        const CharacterRegion& withDoodle = regionNamed(afterDrop, "mouth-left");
        cv::Mat doodle(256, 256, CV_8UC4, cv::Scalar::all(0)); // the 23x37 layer on the transparent canvas, at 0,0
        cv::Mat green;
        cv::cvtColor(cv::imread(oddPng_.toStdString()), green, cv::COLOR_BGR2BGRA);
        green.copyTo(doodle(cv::Rect(0, 0, green.cols, green.rows)));
        QVERIFY(samePixels(withDoodle.sample(kSmileLeft, 1)->image, doodle(withDoodle.placement)));
        w->document()->undoStack()->undo();
        w->document()->undoStack()->undo();
        QVERIFY(!db::Project::open(file.toStdString(), db::Project::Access::ReadOnly).characters().find("layered"));
        // Without a layer named neutral the bottom layer is the neutral face (this ORA has no mergedimage.png),
        // and the log and the status bar say so.
        const QString paper = path("paper.ora");
        writeOra(paper, "paper");
        prompts_.trigger(*w, "actionImportLayered", {paper, "New character", "drawn"});
        QVERIFY2(prompts_.errors.isEmpty(), qPrintable(prompts_.errors.join("\n")));
        const QString said = "no layer named \"neutral\": the bottom layer \"paper\" is the neutral face";
        QVERIFY(w->logView()->toPlainText().contains(said));
        QVERIFY2(w->statusBar()->currentMessage().contains(said), qPrintable(w->statusBar()->currentMessage()));
        cv::Mat neutral;
        cv::cvtColor(cv::imread(neutralPng_.toStdString()), neutral, cv::COLOR_BGR2BGRA);
        QVERIFY(samePixels(stored(file, "drawn").neutral, neutral));
        w->document()->undoStack()->undo();
        // A truncated file is refused with a message naming it; nothing changes.
        QByteArray bytes = fileBytes(ora);
        bytes.truncate(bytes.size() / 2);
        QFile cut(path("cut.ora"));
        QVERIFY(cut.open(QIODevice::WriteOnly));
        cut.write(bytes);
        cut.close();
        const QByteArray before = projectBytes(file);
        // The file is read before the target is asked: "Into which character?" is not asked of a file that
        // cannot be imported.
        prompts_.trigger(*w, "actionImportLayered", {path("cut.ora")});
        QCOMPARE(prompts_.errors.size(), 1);
        QVERIFY2(prompts_.errors.first().contains("cut.ora"), qPrintable(prompts_.errors.first()));
        QCOMPARE(projectBytes(file), before);
    }

    void posePreviewComposesAsRenderDoes()
    {
        const QString file = path("pose.coart");
        auto w = windowWithCharacter(file);
        selectRegion(*w, "mouth-left");
        QVERIFY(dropFiles(states(*w)->slot(kSmileLeft, 1), {smilePng_}));
        ui::PosePreview* preview = w->characterEditor()->posePreview();
        preview->setLevel(kSmileLeft, 1.0);
        const Character c = stored(file, "kit");
        std::vector<double> levels(defaultTemplate().muscles.size(), 0.0);
        levels[kSmileLeft] = 1.0;
        const Compositor compositor(c);
        const cv::Mat expected = compositor.compose(characterMix(c, levels, BlendMode::Hard));
        QVERIFY(samePixels(preview->frame(), expected));
        QVERIFY(!samePixels(preview->frame(), compositor.compose(characterMix(c, std::vector<double>(defaultTemplate().muscles.size(), 0.0), BlendMode::Hard))));
        // A state picked for the region overrides the sliders: neutral.
        preview->setRegionState("mouth-left", -1, 0);
        QVERIFY(samePixels(preview->frame(), compositor.compose(characterMix(c, std::vector<double>(defaultTemplate().muscles.size(), 0.0), BlendMode::Hard))));
        // A state edit refreshes the preview (its time is measured in the bench, reported in the README).
        preview->setRegionState("mouth-left", kSmileLeft, 1);
        QVERIFY(samePixels(preview->frame(), expected));
        w->document()->undoStack()->undo(); // the smile goes back to its placeholder
        const Character undone = stored(file, "kit");
        QVERIFY(samePixels(preview->frame(), Compositor(undone).compose(characterMix(undone, levels, BlendMode::Hard))));
        QVERIFY(!samePixels(preview->frame(), expected));
        QVERIFY(preview->lastRefreshMs() > 0);
    }
};

QTEST_MAIN(TestStudioEdit)
#include "test_studio_edit.moc"
