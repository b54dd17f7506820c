#pragma once
// StartPage — what the studio's centre shows when no editor or player is in it. With no project open: a start page
// (the recent projects, New Project, Open Project, Open the Example, the user guide), so a first run is one click
// from a working project; with one open: the hint of what to do next. The hint is the QLabel "welcome", whose text
// MainWindow sets.
#include <QWidget>

class QLabel;
class QListWidget;
class QPushButton;

namespace coart::ui {

class MainWindow;

class StartPage : public QWidget {
    Q_OBJECT
public:
    StartPage(MainWindow& window, const QString& welcomeText, QWidget* parent = nullptr);

    /// Shows the start controls when `window` has no project, and the recent projects as they are now.
    void refresh();

private:
    MainWindow& window_;
    QWidget* start_;
    QListWidget* recent_;
    QPushButton* example_;
};

/// Opens the example project installed with the studio (core/io/DataPaths.h: exampleProjectFile()). The installed
/// file is read-only, so the studio works on the user's own copy in its data folder, made the first time (edits to
/// it are kept; delete the copy to start over). False, with the reason shown through the window's prompts, when
/// the example is not installed or cannot be copied.
bool openExampleProject(MainWindow& window);

/// The user's copy of the example project (in QStandardPaths' AppDataLocation).
QString exampleProjectCopy();

/// Shows the installed user guide (docDir()/user-guide.md) in the studio's guide window (ui/GuideViewer.h); false,
/// with a message, when it is not installed or cannot be read.
bool openUserGuide(MainWindow& window);

} // namespace coart::ui
