#pragma once
// Answering the studio's questions from a test: native file dialogs cannot be driven and a modal message box
// would block, so the window's StudioPrompts are replaced by functions that answer from a list, in order, and
// collect the errors the window reports. Header-only; for QtTest cases on a ui::MainWindow.
#include "ui/MainWindow.h"

#include <QAction>
#include <QStringList>
#include <QtTest>

namespace coart::test {

struct ScriptedPrompts {
    QStringList answers;    ///< what the next prompts answer, in order
    QStringList unexpected; ///< prompts that found no answer
    QStringList errors;     ///< errors the window reported, as "title: text"
    QStringList asked;      ///< the items the last chooseItem offered
    QStringList written;    ///< what the window said it wrote, as "title: text | path"

    QString answer(const QString& title)
    {
        if (answers.isEmpty()) {
            unexpected << title;
            return {};
        }
        return answers.takeFirst();
    }

    /// Makes `w` ask and report through this object (which must outlive the window's use of it).
    void install(ui::MainWindow& w)
    {
        ui::StudioPrompts p;
        p.openFile = [this](const QString& title, const QString&) { return answer(title); };
        p.saveFile = [this](const QString& title, const QString&, const QString&) { return answer(title); };
        p.chooseFolder = [this](const QString& title) { return answer(title); };
        p.chooseItem = [this](const QString& title, const QString&, const QStringList& items) {
            asked = items;
            const QString a = answer(title);
            // An answer the dialog would not offer is a mistake in the test, not a choice.
            if (!a.isEmpty() && !items.contains(a))
                unexpected << title + ": \"" + a + "\" is not among " + items.join(", ");
            return a;
        };
        p.choose = [this](const QString& title, const QString&, const QStringList& choices) {
            asked = choices;
            const QString a = answer(title);
            if (!a.isEmpty() && !choices.contains(a))
                unexpected << title + ": \"" + a + "\" is not among " + choices.join(", ");
            return a;
        };
        p.confirm = [this](const QString& title, const QString&) {
            const QString a = answer(title);
            if (a != "yes" && a != "no")
                unexpected << title + ": a confirmation answers \"yes\" or \"no\", not \"" + a + "\"";
            return a == "yes";
        };
        p.askText = [this](const QString& title, const QString&, const QString&) { return answer(title); };
        p.showError = [this](const QString& title, const QString& text) { errors << title + ": " + text; };
        p.showWritten = [this](const QString& title, const QString& text, const QString& path) {
            written << title + ": " + text + " | " + path;
        };
        w.setPrompts(p);
    }

    /// Triggers the action `name` with the prompts answering `script`; all of them must be asked for.
    void trigger(ui::MainWindow& w, const char* name, const QStringList& script)
    {
        QAction* a = w.findChild<QAction*>(name);
        QVERIFY2(a, name);
        QVERIFY2(a->isEnabled(), name);
        answers = script;
        unexpected.clear();
        a->trigger();
        QVERIFY2(answers.isEmpty(), qPrintable(answers.join(", ")));
        QVERIFY2(unexpected.isEmpty(), qPrintable(unexpected.join(", ")));
    }
};

} // namespace coart::test
