// What the fuzzers found (`make fuzz`, fuzz/): every input in tests/data/fuzz/TARGET/ once crashed, leaked or hit
// undefined behaviour in TARGET's reader. Each is replayed through the very code the fuzzer ran
// (fuzz/FuzzReaders.h) and must now be refused with a coart::Error that names the input — not a crash, not
// another exception type (which would escape the CLI's and the studio's error handling), not accepted.
// Under `make sanitize` a sanitizer report fails the test as well.
#include "core/Error.h"
#include "fuzz/FuzzReaders.h"

#include <QtTest>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

namespace fs = std::filesystem;

class FuzzRegressionTest : public QObject {
    Q_OBJECT

    static fs::path dataDir() { return fs::path(qEnvironmentVariable("COART_SOURCE_DIR").toStdString()) / "tests/data/fuzz"; }

private slots:
    void everyFolderIsATarget()
    {
        QVERIFY2(fs::is_directory(dataDir()), ("no " + dataDir().string() + " (COART_SOURCE_DIR unset?)").c_str());
        const auto& names = coart::fuzz::targetNames();
        for (const auto& entry : fs::directory_iterator(dataDir())) {
            const std::string name = entry.path().filename().string();
            QVERIFY2(entry.is_directory() && std::find(names.begin(), names.end(), name) != names.end(),
                     (entry.path().string() + " is not a fuzz target's folder").c_str());
        }
    }

    void refusedCleanly_data()
    {
        QTest::addColumn<QString>("target");
        QTest::addColumn<QString>("file");
        int inputs = 0;
        for (const std::string& target : coart::fuzz::targetNames()) {
            const fs::path dir = dataDir() / target;
            if (!fs::is_directory(dir))
                continue;
            std::vector<fs::path> files;
            for (const auto& entry : fs::directory_iterator(dir))
                files.push_back(entry.path());
            std::sort(files.begin(), files.end());
            for (const fs::path& f : files) {
                QTest::newRow((target + "/" + f.filename().string()).c_str())
                    << QString::fromStdString(target) << QString::fromStdString(f.string());
                ++inputs;
            }
        }
        QVERIFY2(inputs > 0, "no inputs in tests/data/fuzz");
    }

    void refusedCleanly()
    {
        QFETCH(QString, target);
        QFETCH(QString, file);
        std::ifstream in(file.toStdString(), std::ios::binary);
        const std::vector<std::uint8_t> bytes{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
        QVERIFY2(!bytes.empty() || in.good(), qPrintable(file + " is unreadable"));
        const std::string t = target.toStdString();
        try {
            coart::fuzz::readInput(t, bytes.data(), bytes.size());
            QFAIL(qPrintable(file + " was accepted; it should be refused"));
        } catch (const coart::Error& e) {
            // The message names what was read: the file (for a character folder, its manifest).
            const std::string what = e.what();
            const std::string input = coart::fuzz::inputPath(t).string();
            QVERIFY2(what.find(input) != std::string::npos,
                     qPrintable(QString::fromStdString("message \"" + what + "\" does not name " + input)));
        }
    }
};

QTEST_GUILESS_MAIN(FuzzRegressionTest)
#include "test_fuzz_regressions.moc"
