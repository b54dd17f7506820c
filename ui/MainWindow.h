#pragma once
// MainWindow — the studio's top-level window. For now it shows the face template (muscles and co-articulation
// regions); the editors, the live preview and the training wizard dock into it as they arrive.
#include "core/model/FaceTemplate.h"

#include <QMainWindow>

class QTreeWidget;

namespace coart::ui {

class MainWindow : public QMainWindow {
    Q_OBJECT
public:
    explicit MainWindow(QWidget* parent = nullptr);

    /// Shows `t` in the template view.
    void setTemplate(const FaceTemplate& t);
    /// Opens a project file read-only and shows its template and contents; a bad file gets a dialog naming it
    /// and the problem, and the window stays as it was. Returns whether it opened.
    bool openProject(const QString& path);
    const QTreeWidget* templateView() const { return templateView_; }

private:
    QTreeWidget* templateView_ = nullptr;
};

} // namespace coart::ui
