#pragma once
// The README's pictures of the training wizard (`coart-studio --screenshot OUT.png PROJECT --wizard-page PAGE
// --wizard-session DIR`): the wizard opened from Actor ▸ Training Session… and driven through its pages as a user
// would — each clip of the session folder DIR (`coart synth session`, `coart session`) chosen and stored on its
// page, the review loaded, the model trained — up to PAGE, which is then grabbed.
#include <QImage>
#include <QString>
#include <QStringList>

namespace coart::ui {

class MainWindow;

/// The pages a screenshot can show: actor, source, source-live (a live stream's picture: the session's neutral
/// clip played in real time), neutral, GESTURE (a template gesture's page), GESTURE-live (its page with a live
/// stream before the recording: the session's clip of the gesture played in real time), coarticulation, review,
/// regions, train, report.
QStringList wizardScreenshotPages();

/// Drives the wizard of `window` (a writable project open) as above and grabs `page`. `actor`: the actor trained.
/// On failure returns a null image and sets `error` (one line).
QImage wizardScreenshot(MainWindow& window, const QString& page, const QString& sessionDir, const QString& actor,
                        QString& error);

} // namespace coart::ui
