#pragma once
// counted — "1 actor", "2 actors". The studio ships no translation file, and without one Qt's tr("%n actor(s)")
// shows "1 actor(s)"; its text is English, so the two forms are chosen here. `one` and `many` hold %1 for the
// count (further arguments follow as %2, %3 … with .arg()).
#include <QString>

namespace coart::ui {

inline QString counted(qint64 n, const QString& one, const QString& many) { return (n == 1 ? one : many).arg(n); }

} // namespace coart::ui
