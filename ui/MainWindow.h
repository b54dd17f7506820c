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
    const QTreeWidget* templateView() const { return templateView_; }

private:
    QTreeWidget* templateView_ = nullptr;
};

} // namespace coart::ui
