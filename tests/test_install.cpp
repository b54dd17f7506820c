// test_install — the install tree as the Debian package ships it: `cmake --install` staged with DESTDIR under
// /usr, then every file the package needs, the installed programs run from outside the source tree, the desktop
// entry and AppStream metadata validated, the MIME database recognising a project by its content, the man pages
// and the bash completion. Validators that are not installed skip their case with a message naming the package.
#include "core/Version.h"

#include <QDir>
#include <QDirIterator>
#include <QFile>
#include <QFileInfo>
#include <QProcess>
#include <QRegularExpression>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QtTest>

namespace {

struct Run {
    int code = -1;
    QByteArray out, err;
};

Run run(const QString& program, const QStringList& args, const QString& workingDir = {},
        const QProcessEnvironment& env = QProcessEnvironment::systemEnvironment(), int timeoutMs = 300000)
{
    QProcess p;
    p.setProcessEnvironment(env);
    if (!workingDir.isEmpty())
        p.setWorkingDirectory(workingDir);
    p.start(program, args);
    if (!p.waitForFinished(timeoutMs)) {
        p.kill();
        p.waitForFinished();
        return {-1, {}, program.toUtf8() + " did not finish"};
    }
    return {p.exitStatus() == QProcess::NormalExit ? p.exitCode() : -1, p.readAllStandardOutput(), p.readAllStandardError()};
}

QByteArray describe(const Run& r) { return "exit " + QByteArray::number(r.code) + "\n" + r.out + r.err; }

} // namespace

class TestInstall : public QObject {
    Q_OBJECT

    QTemporaryDir tmp_;
    QString stage_; ///< DESTDIR
    QString usr_;   ///< DESTDIR/usr

    QString bin(const QString& name) const { return usr_ + "/bin/" + name; }

private slots:
    void initTestCase()
    {
        QVERIFY(tmp_.isValid());
        stage_ = tmp_.filePath("stage");
        usr_ = stage_ + "/usr";
        // What `make package` does through CPack: the install rules under /usr, into a staging folder.
        QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
        env.insert("DESTDIR", stage_);
        const Run install = run(COART_CMAKE_COMMAND, {"--install", COART_BUILD_DIR, "--prefix", "/usr"}, {}, env);
        QVERIFY2(install.code == 0, describe(install).constData());
    }

    void everyFileThePackageNeedsIsThere()
    {
        const QString id = "org.coartstudio.CoArtStudio";
        QStringList files = {
            "bin/coart", "bin/coart-studio", COART_PLUGIN_DIR "/coart-media.so", COART_PLUGIN_DIR "/coart-video-file.so",
            "share/coart-studio/characters/pip/manifest.json", "share/coart-studio/characters/pip/neutral.svg",
            "share/coart-studio/templates/default.json",
            "share/coart-studio/example/example.coart",
            "share/applications/" + id + ".desktop", "share/metainfo/" + id + ".metainfo.xml",
            "share/mime/packages/" + id + ".xml", "share/icons/hicolor/scalable/apps/" + id + ".svg",
            "share/man/man1/coart.1.gz", "share/man/man1/coart-studio.1.gz",
            "share/bash-completion/completions/coart",
            "share/doc/coart-studio/README.md", "share/doc/coart-studio/CHANGELOG.md",
            "share/doc/coart-studio/copyright", "share/doc/coart-studio/changelog.gz",
            "share/doc/coart-studio/user-guide.md", "share/doc/coart-studio/cli.md",
            "share/doc/coart-studio/project-format.md", "share/doc/coart-studio/images/studio-file.png",
        };
        for (const char* size : {"16x16", "24x24", "32x32", "48x48", "64x64", "128x128", "256x256", "512x512"})
            files << QString("share/icons/hicolor/%1/apps/%2.png").arg(size, id);
        for (const QString& f : files) {
            const QFileInfo info(usr_ + "/" + f);
            QVERIFY2(info.isFile() && info.size() > 0, qPrintable("missing or empty: /usr/" + f));
            // Real files, not links into the build or source tree (as the build tree's data folder has them).
            QVERIFY2(!info.isSymLink(), qPrintable("a symbolic link: /usr/" + f));
        }
        QVERIFY(QFileInfo(bin("coart")).isExecutable());
        // Every state of every region of pip, as the source tree has them.
        const QDir source(QString(COART_SOURCE_DIR) + "/characters/pip");
        QDirIterator it(source.path(), QDir::Files, QDirIterator::Subdirectories);
        int states = 0;
        while (it.hasNext()) {
            const QString rel = source.relativeFilePath(it.next());
            QVERIFY2(QFileInfo::exists(usr_ + "/share/coart-studio/characters/pip/" + rel), qPrintable(rel));
            ++states;
        }
        QVERIFY(states > 50);
        // Nothing of the build's own: no test executables, no benchmarks, no build tools.
        QVERIFY(!QFileInfo::exists(bin("coart-bench")));
        QVERIFY(!QFileInfo::exists(bin("coart-render-icon")));
        QCOMPARE(QDir(usr_ + "/bin").entryList(QDir::Files).size(), 2);
    }

    void installedCoartRunsTheDemoFromElsewhere()
    {
        // From a folder that is neither the source nor the build tree: the data must come from the install prefix.
        QTemporaryDir elsewhere;
        const QString out = elsewhere.filePath("x");
        // A 2 s performance instead of 10 keeps the test quick; everything else is the demo as it ships.
        const Run demo = run(bin("coart"), {"demo", "--out", out, "--seconds", "2"}, elsewhere.path());
        QVERIFY2(demo.code == 0, describe(demo).constData());
        for (const char* f : {"demo.mp4", "demo.coart", "curves.csv", "curves.png", "demo-report.json"})
            QVERIFY2(QFileInfo(out + "/" + f).size() > 0, f);
        // The default character is the installed one: with the installed pip gone the demo says where it looked.
        QVERIFY(QFile::rename(usr_ + "/share/coart-studio/characters/pip/manifest.json", tmp_.filePath("manifest.json")));
        const Run missing = run(bin("coart"), {"demo", "--out", elsewhere.filePath("y")}, elsewhere.path());
        QVERIFY(QFile::rename(tmp_.filePath("manifest.json"), usr_ + "/share/coart-studio/characters/pip/manifest.json"));
        QCOMPARE(missing.code, 1);
        QVERIFY2(missing.err.contains(qPrintable(usr_ + "/share/coart-studio/characters/pip")), missing.err.constData());
    }

    void installedProgramsLoadNoMediaLibraryAtStart()
    {
        // The media libraries (OpenCV's videoio and imgcodecs, FFmpeg, GStreamer, and GDAL under imgcodecs) are the
        // media plugin's, loaded on first use (core/io/MediaPlugin.h), never the programs' own: the dynamic loader
        // lists what it would load before main() (LD_TRACE_LOADED_OBJECTS, what ldd does).
        for (const char* program : {"coart", "coart-studio"}) {
            QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
            env.insert("LD_TRACE_LOADED_OBJECTS", "1");
            const Run trace = run(bin(program), {}, {}, env);
            QVERIFY2(trace.code == 0, describe(trace).constData());
            QVERIFY2(trace.out.contains("libopencv_core"), trace.out.constData()); // the trace itself worked
            for (const char* lib : {"libopencv_videoio", "libopencv_imgcodecs", "libavformat", "libavcodec",
                                    "libswresample", "libgstreamer", "libgstapp", "libgdal"})
                QVERIFY2(!trace.out.contains(lib), qPrintable(QString(program) + " loads " + lib + " at start:\n" +
                                                              QString::fromUtf8(trace.out)));
        }
        // The plugin has them, and resolves against this system's libraries (the loader's --list, what ldd runs).
        const Run plugin = run("/lib64/ld-linux-x86-64.so.2", {"--list", usr_ + "/" COART_PLUGIN_DIR "/coart-media.so"});
        QVERIFY2(plugin.code == 0, describe(plugin).constData());
        QVERIFY2(plugin.out.contains("libopencv_videoio") && plugin.out.contains("libavformat"), plugin.out.constData());
        QVERIFY2(!plugin.out.contains("not found"), plugin.out.constData());
        // The video-file plugin has FFmpeg's and none of videoio, imgcodecs or GStreamer (core/io/VideoFileBackend.h).
        const Run files = run("/lib64/ld-linux-x86-64.so.2", {"--list", usr_ + "/" COART_PLUGIN_DIR "/coart-video-file.so"});
        QVERIFY2(files.code == 0, describe(files).constData());
        QVERIFY2(files.out.contains("libavformat") && files.out.contains("libswscale"), files.out.constData());
        for (const char* lib : {"libopencv_videoio", "libopencv_imgcodecs", "libgstreamer", "libgdal", "not found"})
            QVERIFY2(!files.out.contains(lib), qPrintable("coart-video-file.so: " + QString(lib) + "\n" + QString::fromUtf8(files.out)));
    }

    void oneVersionEverywhere()
    {
        const Run cli = run(bin("coart"), {"--version"});
        QVERIFY2(cli.out.startsWith(QByteArray("coart ") + coart::kFullVersion + " ("), cli.out.constData());
        QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
        env.remove("QT_QPA_PLATFORM"); // --version needs no display
        env.remove("DISPLAY");
        const Run studio = run(bin("coart-studio"), {"--version"}, {}, env);
        QVERIFY2(studio.code == 0 && studio.out.contains(QByteArray("CoArt Studio ") + coart::kFullVersion), describe(studio).constData());
        QFile metainfo(usr_ + "/share/metainfo/org.coartstudio.CoArtStudio.metainfo.xml");
        QVERIFY(metainfo.open(QIODevice::ReadOnly));
        QVERIFY(metainfo.readAll().contains(QByteArray("<release version=\"") + coart::kVersion + "\""));
    }

    // The package's Version is the programs' version (cmake/CoartVersion.cmake): CPack's configuration has it, the
    // installed Debian changelog names it, dpkg accepts it, and a checkout's snapshot sorts before the release.
    void packageVersionIsTheProgramsVersion()
    {
        QFile config(COART_BUILD_DIR "/CPackConfig.cmake");
        QVERIFY2(config.open(QIODevice::ReadOnly), qPrintable(config.fileName()));
        const QByteArray line = QByteArray("set(CPACK_PACKAGE_VERSION \"") + coart::kFullVersion + "\")";
        QVERIFY2(config.readAll().contains(line), line.constData());

        const Run changelog = run("gzip", {"-dc", usr_ + "/share/doc/coart-studio/changelog.gz"});
        QVERIFY2(changelog.code == 0, describe(changelog).constData());
        const QByteArray entry = QByteArray("coart-studio (") + coart::kFullVersion + ") ";
        QVERIFY2(changelog.out.startsWith(entry), changelog.out.left(200).constData());

        const QString revision = QString::fromUtf8(coart::kRevision);
        if (!revision.isEmpty()) {
            // The commit's UTC date and time, then its hash: successive snapshots sort in commit order.
            static const QRegularExpression form("^git[0-9]{8}\\.[0-9]{6}\\.[0-9a-f]{7,}(\\.dirty)?$");
            QVERIFY2(form.match(revision).hasMatch(), qPrintable(revision));
            QCOMPARE(QByteArray(coart::kFullVersion), QByteArray(coart::kVersion) + "~" + revision.toUtf8());
        }
        const QString dpkg = QStandardPaths::findExecutable("dpkg");
        if (dpkg.isEmpty())
            QSKIP("dpkg not found: the version's form is not checked");
        const Run valid = run(dpkg, {"--validate-version", coart::kFullVersion});
        QVERIFY2(valid.code == 0, describe(valid).constData());
        if (!revision.isEmpty()) {
            const Run before = run(dpkg, {"--compare-versions", coart::kFullVersion, "lt", coart::kVersion});
            QVERIFY2(before.code == 0, qPrintable(QString("%1 does not sort before %2").arg(coart::kFullVersion, coart::kVersion)));
        }
    }

    void desktopEntryValidates()
    {
        const QString validator = QStandardPaths::findExecutable("desktop-file-validate");
        if (validator.isEmpty())
            QSKIP("desktop-file-validate not found (Debian package desktop-file-utils)");
        const Run r = run(validator, {usr_ + "/share/applications/org.coartstudio.CoArtStudio.desktop"});
        QVERIFY2(r.code == 0 && r.out.isEmpty() && r.err.isEmpty(), describe(r).constData());
    }

    void metainfoValidates()
    {
        const QString validator = QStandardPaths::findExecutable("appstreamcli");
        if (validator.isEmpty())
            QSKIP("appstreamcli not found (Debian package appstream)");
        const Run r = run(validator, {"validate", "--no-net", "--explain",
                                      usr_ + "/share/metainfo/org.coartstudio.CoArtStudio.metainfo.xml"});
        QVERIFY2(r.code == 0, describe(r).constData());
    }

    void mimeDatabaseKnowsAProjectByItsContent()
    {
        const QString update = QStandardPaths::findExecutable("update-mime-database");
        const QString xdgMime = QStandardPaths::findExecutable("xdg-mime");
        const QString gio = QStandardPaths::findExecutable("gio");
        if (update.isEmpty())
            QSKIP("update-mime-database not found (Debian package shared-mime-info)");
        if (xdgMime.isEmpty() || gio.isEmpty())
            QSKIP("xdg-mime or gio not found (Debian packages xdg-utils, libglib2.0-bin)");
        // A private MIME database: the system's types and the package's, nothing of the user's.
        const QString share = tmp_.filePath("share");
        QVERIFY(QDir().mkpath(share + "/mime/packages"));
        QVERIFY(QFile::copy("/usr/share/mime/packages/freedesktop.org.xml", share + "/mime/packages/freedesktop.org.xml"));
        QVERIFY(QFile::copy(usr_ + "/share/mime/packages/org.coartstudio.CoArtStudio.xml",
                            share + "/mime/packages/org.coartstudio.CoArtStudio.xml"));
        QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
        env.insert("XDG_DATA_DIRS", share);
        env.insert("XDG_DATA_HOME", tmp_.filePath("no-user-data"));
        const Run updated = run(update, {share + "/mime"}, {}, env);
        QVERIFY2(updated.code == 0 && updated.err.isEmpty(), describe(updated).constData());

        // A project under a name that says nothing, and a plain SQLite database named like a project.
        QTemporaryDir files;
        const QString project = files.filePath("a-project.coart");
        QVERIFY2(run(bin("coart"), {"new", project}).code == 0, "coart new");
        const QString renamed = files.filePath("no-extension");
        QVERIFY(QFile::copy(project, renamed));
        // (Named *.coart, it would be taken for a project: a name that matches is believed unless the content
        // says a type that is no relative, and a project is an SQLite file. The studio then says what it is.)
        const QString impostor = files.filePath("impostor");
        {
            // An SQLite database with another application id: the header's first 100 bytes of a real one, the id
            // (offset 68) changed. Only the magic is read, so the rest of the file does not matter.
            QFile in(project), out(impostor);
            QVERIFY(in.open(QIODevice::ReadOnly) && out.open(QIODevice::WriteOnly));
            QByteArray bytes = in.readAll();
            bytes[68] = 'X';
            out.write(bytes);
        }
        env.insert("XDG_CURRENT_DESKTOP", "GNOME"); // xdg-mime asks gio, which reads the shared MIME database
        auto type = [&](const QString& file) {
            const Run r = run(xdgMime, {"query", "filetype", file}, {}, env);
            return r.code == 0 ? r.out.trimmed() : describe(r);
        };
        QCOMPARE(type(project), QByteArray("application/x-coart-project"));
        QCOMPARE(type(renamed), QByteArray("application/x-coart-project")); // by content
        QCOMPARE(type(impostor), QByteArray("application/vnd.sqlite3"));    // the id decides, not the name
    }

    void manPagesAndCompletion()
    {
        for (const char* page : {"coart", "coart-studio"}) {
            const Run r = run("gzip", {"-dc", usr_ + "/share/man/man1/" + page + ".1.gz"});
            QVERIFY2(r.code == 0 && r.out.contains(".TH") && r.out.contains(coart::kFullVersion), page);
            // Titled and named after the program (help2man takes the name from --version's first word otherwise:
            // the studio's "CoArt Studio 0.1.0" made a page COART(1) named "CoArt").
            const QByteArray name = QByteArray(page);
            QVERIFY2(r.out.contains(".TH " + name.toUpper() + " \"1\"") && r.out.contains(".SH NAME\n" + name + " \\-"),
                     page);
        }
        const Run coartPage = run("gzip", {"-dc", usr_ + "/share/man/man1/coart.1.gz"});
        QVERIFY(coartPage.out.contains("analyze") && coartPage.out.contains("demo"));

        const QString framework = "/usr/share/bash-completion/bash_completion";
        if (!QFileInfo::exists(framework))
            QSKIP("bash-completion not found (Debian package bash-completion)");
        // Completes as bash would at `coart char<TAB>` and `coart take <TAB>` and `coart demo --ou<TAB>`.
        auto complete = [&](const QString& line, int word) {
            const QString script = QString("source %1; source %2; COMP_WORDS=(%3); COMP_CWORD=%4; COMP_LINE='%3'; "
                                           "COMP_POINT=${#COMP_LINE}; _coart; printf '%s\\n' \"${COMPREPLY[@]}\"")
                                       .arg(framework, usr_ + "/share/bash-completion/completions/coart", line)
                                       .arg(word);
            QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
            env.insert("PATH", usr_ + "/bin:" + env.value("PATH"));
            return run("bash", {"-c", script}, {}, env).out.split('\n');
        };
        QVERIFY(complete("coart char", 1).contains("character"));
        const QList<QByteArray> take = complete("coart take ''", 2);
        QVERIFY2(take.contains("list") && take.contains("render"), take.join(' ').constData());
        QVERIFY(complete("coart demo --ou", 2).contains("--out"));
    }
};

QTEST_GUILESS_MAIN(TestInstall)
#include "test_install.moc"
