// ui: the studio's main window in a real (offscreen) Qt window.
#include "ui/MainWindow.h"

#include <QtTest>
#include <QTreeWidget>

class TestUi : public QObject {
    Q_OBJECT
private slots:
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
};

QTEST_MAIN(TestUi)
#include "test_ui.moc"
