#include "ui/WheelGuard.h"

#include <QAbstractScrollArea>
#include <QCoreApplication>
#include <QEvent>
#include <QWidget>

namespace coart::ui {

void WheelGuard::install(QWidget* control)
{
    static WheelGuard* guard = new WheelGuard(QCoreApplication::instance());
    control->setFocusPolicy(Qt::StrongFocus); // a click or Tab focuses it; the wheel does not
    control->installEventFilter(guard);
}

bool WheelGuard::eventFilter(QObject* watched, QEvent* event)
{
    if (event->type() != QEvent::Wheel)
        return false;
    auto* control = qobject_cast<QWidget*>(watched);
    if (!control || control->hasFocus())
        return false;
    for (QWidget* w = control->parentWidget(); w; w = w->parentWidget())
        if (auto* area = qobject_cast<QAbstractScrollArea*>(w)) {
            QCoreApplication::sendEvent(area->viewport(), event);
            return true;
        }
    return true; // no scroll area: the wheel does nothing rather than change the value
}

} // namespace coart::ui
