#include "ui/CharacterImports.h"

#include "core/Error.h"
#include "core/art/LayerMapping.h"
#include "core/art/LayeredImage.h"
#include "core/render/CharacterEditing.h"
#include "db/VideoExtraction.h"
#include "ui/Counted.h"
#include "ui/MainWindow.h"
#include "ui/ProgressTask.h"
#include "ui/ProjectDocument.h"
#include "ui/commands/CharacterCommands.h"
#include "ui/commands/EntityCommands.h"

#include <QFileInfo>
#include <QStatusBar>

#include <optional>

namespace coart::ui {

namespace {

QString q(const std::string& s) { return QString::fromStdString(s); }

/// "New character" or one of the project's characters; nothing on cancel. `existing` is its id (0: new).
std::optional<QString> chooseTarget(MainWindow& w, const QString& title, long long& existing)
{
    const QString fresh = QObject::tr("New character");
    QStringList items{fresh};
    const auto characters = w.project()->characters().list();
    for (const auto& c : characters)
        items << q(c.name);
    const QString choice = w.prompts().chooseItem(title, QObject::tr("Into which character?"), items);
    if (choice.isEmpty())
        return std::nullopt;
    existing = 0;
    for (const auto& c : characters)
        if (q(c.name) == choice)
            existing = c.id;
    return choice == fresh ? QString() : choice;
}

} // namespace

bool storeAsCommand(MainWindow& w, Character character, long long existing, const QString& text)
{
    ProjectDocument& doc = *w.document();
    if (existing > 0)
        return doc.push(new ReplaceCharacterCommand(doc, existing, std::move(character), text));
    auto* add = new AddCharacterCommand(doc, std::move(character), text);
    if (!doc.push(add))
        return false;
    w.editCharacter(add->characterId());
    return true;
}

void importLayeredArt(MainWindow& w)
{
    if (!w.document() || w.isReadOnly())
        return;
    const QString file = w.prompts().openFile(QObject::tr("Import layered art"),
                                              QObject::tr("Layered art (*.ora *.psd);;All files (*)"));
    if (file.isEmpty())
        return;
    // The file is read first: one that cannot be read is said before any question about where it goes.
    std::optional<LayeredImage> art;
    ProgressTask task(&w, QObject::tr("Reading %1…").arg(QFileInfo(file).fileName()));
    const ProgressTask::Result r = task.run([&](const StepProgress& progress) {
        art = readLayeredFile(file.toStdString(), {}, progress);
    });
    if (r.outcome == ProgressTask::Outcome::Cancelled)
        return;
    if (r.outcome == ProgressTask::Outcome::Failed) {
        w.reportError(QObject::tr("Cannot import layered art"), file, r.error);
        return;
    }
    long long existing = 0;
    const auto target = chooseTarget(w, QObject::tr("Import %1").arg(QFileInfo(file).fileName()), existing);
    if (!target)
        return;
    QString name = *target;
    if (existing == 0) {
        name = w.prompts().askText(QObject::tr("New character"), QObject::tr("Name:"), QFileInfo(file).baseName());
        if (name.isEmpty())
            return;
    }
    try {
        ProjectDocument& doc = *w.document();
        const LayeredImport imported = existing > 0 ? importLayeredInto(*art, doc.character(existing), doc.faceTemplate())
                                                    : importLayeredAsNew(*art, name.toStdString(), doc.faceTemplate());
        if (!storeAsCommand(w, imported.character, existing,
                            QObject::tr("Import %1 into %2").arg(QFileInfo(file).fileName(), name)))
            return;
        w.log(QObject::tr("%1: %2 layers mapped into \"%3\", %4 unmatched")
                  .arg(file)
                  .arg(imported.mapped.size())
                  .arg(name)
                  .arg(imported.unmatched.size()));
        if (!imported.neutralStandIn.empty()) {
            // Not a refusal: a Photoshop file drawn without the naming convention still makes a character.
            w.log(QObject::tr("  %1").arg(q(imported.neutralStandIn)));
            w.statusBar()->showMessage(q(imported.neutralStandIn));
        }
        for (const auto& u : imported.unmatched)
            w.log(QObject::tr("  unmatched layer \"%1\": %2 — drag it from the Unmatched Layers panel onto a state slot")
                      .arg(q(u.layer), q(u.reason)));
        w.showUnmatchedLayers(*art, imported.unmatched);
    } catch (const std::exception& e) {
        w.reportError(QObject::tr("Cannot import layered art"), file, q(e.what()));
    }
}

void extractStatesFromVideo(MainWindow& w)
{
    if (!w.document() || w.isReadOnly())
        return;
    const db::Project& p = *w.project();
    QStringList actors;
    for (const auto& a : p.actors().list())
        if (!p.models().list(a.id).empty())
            actors << q(a.name);
    if (actors.isEmpty()) {
        w.reportError(QObject::tr("Nothing to extract from"), w.document()->path(),
                      QObject::tr("the project has no trained actor: train one first (Actor ▸ Training Session…)"));
        return;
    }
    db::VideoExtractionRequest request;
    const QString actor = w.prompts().chooseItem(QObject::tr("Extract states from video"), QObject::tr("Actor:"), actors);
    if (actor.isEmpty())
        return;
    request.actor = actor.toStdString();
    const auto a = p.actors().find(request.actor);
    request.model = p.models().preferred(a->id)->name; // as `coart character extract` picks it
    QStringList clips;
    for (const auto& s : p.actors().sessions(a->id))
        for (const auto& c : p.clips().list(s.id))
            if (c.gesture != "neutral" && !clips.contains(q(c.name)))
                clips << q(c.name);
    if (clips.isEmpty()) {
        w.reportError(QObject::tr("Nothing to extract from"), w.document()->path(),
                      QObject::tr("actor \"%1\" has no gesture clips").arg(actor));
        return;
    }
    const QString clip = w.prompts().chooseItem(QObject::tr("Extract states from video"), QObject::tr("Clip:"), clips);
    if (clip.isEmpty())
        return;
    request.clip = clip.toStdString();
    long long existing = 0;
    const auto target = chooseTarget(w, QObject::tr("Extract states from %1").arg(clip), existing);
    if (!target)
        return;
    request.character = target->isEmpty() ? std::string() : target->toStdString();
    std::optional<db::VideoExtraction> x;
    ProgressTask task(&w, QObject::tr("Analysing clip %1…").arg(clip));
    const ProgressTask::Result r = task.run([&](const StepProgress& progress) { x = db::extractFromClip(p, request, progress); });
    if (r.outcome == ProgressTask::Outcome::Cancelled)
        return;
    if (r.outcome == ProgressTask::Outcome::Failed) {
        w.reportError(QObject::tr("Cannot extract states"), w.document()->path(), r.error);
        return;
    }
    if (x->created && w.project()->characters().find(x->character.name))
        existing = w.project()->characters().find(x->character.name)->id;
    Character result = x->character;
    if (!x->created && existing > 0) {
        // Video crops must not silently take the place of drawings: ask, as for any step that overwrites art.
        const Character& before = w.document()->character(existing);
        if (const int drawn = drawnStatesReplaced(before, result); drawn > 0) {
            const QString replace = QObject::tr("Replace them");
            const QString fill = QObject::tr("Fill only the empty states");
            const QString choice = w.prompts().choose(
                QObject::tr("Replace drawn states?"),
                counted(drawn, QObject::tr("%1 state of \"%2\" holds art that the frames of clip \"%3\" would replace."),
                        QObject::tr("%1 states of \"%2\" hold art that the frames of clip \"%3\" would replace."))
                    .arg(q(before.name), clip),
                {fill, replace});
            if (choice.isEmpty())
                return;
            if (choice == fill) {
                result = before;
                if (fillPlaceholderStates(result, x->character) == 0) {
                    w.log(QObject::tr("\"%1\": no empty state for clip \"%2\" to fill; nothing changed")
                              .arg(q(before.name), clip));
                    return;
                }
            }
        }
    }
    if (storeAsCommand(w, result, x->created ? 0 : existing,
                       QObject::tr("Extract states of %1 from %2").arg(q(x->character.name), clip)))
        w.log(QObject::tr("%1 states of \"%2\" from clip \"%3\" (%4 frames with the face)")
                  .arg(x->states.size())
                  .arg(q(x->character.name), clip)
                  .arg(x->framesAnalysed));
}

} // namespace coart::ui
