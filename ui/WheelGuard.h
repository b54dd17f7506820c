#pragma once
// WheelGuard — the mouse wheel over a panel of controls scrolls the panel, instead of changing whichever combo
// box or slider happens to be under the cursor (the pose panel's state pickers changed as an artist scrolled
// past them). A guarded control takes the wheel only once the user has clicked it (it has focus); otherwise the
// wheel goes to the scroll area around it.
#include <QObject>

class QWidget;

namespace coart::ui {

class WheelGuard : public QObject {
    Q_OBJECT
public:
    /// Guards `control` (inside a QAbstractScrollArea): it no longer takes focus from the wheel, and an
    /// unfocused wheel scrolls the area. One guard serves every control.
    static void install(QWidget* control);

protected:
    bool eventFilter(QObject* watched, QEvent* event) override;

private:
    using QObject::QObject;
};

} // namespace coart::ui
