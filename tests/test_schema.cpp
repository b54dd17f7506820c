// db: the project file of every released schema version (tests/data/schema/vN.coart, README there) opens in this
// build — read-only without writing a byte of it, and read-write by migrating it — and every entity in it reads
// back the same both ways, is written back and reads again equal; after migration its tables are exactly those of
// a new project. Editing a released migration in db/Schema.cpp, or releasing a version without its fixture, fails.
#include "tests/support/SchemaFixtures.h"

#include "core/model/TemplateJson.h"
#include "db/ActorModelCodec.h"
#include "db/Project.h"
#include "db/Schema.h"
#include "db/Sqlite.h"
#include "db/TakeAudio.h"
#include "db/WizardSessions.h"

#include <QCryptographicHash>
#include <QTemporaryDir>
#include <QtTest>

#include <cstdlib>
#include <fstream>

using namespace coart;
using namespace coart::db;
namespace fs = std::filesystem;

namespace {

// CTest sets COART_SOURCE_DIR (tests/CMakeLists.txt); run by hand, from the repository.
fs::path sourceDir()
{
    const char* dir = std::getenv("COART_SOURCE_DIR");
    return dir ? dir : ".";
}
fs::path fixture(int version) { return sourceDir() / "tests/data/schema" / ("v" + std::to_string(version) + ".coart"); }

std::string fileBytes(const fs::path& file)
{
    std::ifstream in(file, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

std::string digest(const void* data, std::size_t size)
{
    return QCryptographicHash::hash(QByteArrayView(static_cast<const char*>(data), static_cast<qsizetype>(size)),
                                    QCryptographicHash::Sha1)
        .toHex()
        .toStdString();
}
std::string digest(const std::vector<std::uint8_t>& b) { return digest(b.data(), b.size()); }
std::string digest(const cv::Mat& m)
{
    const cv::Mat c = m.isContinuous() ? m : m.clone();
    return std::to_string(c.cols) + "x" + std::to_string(c.rows) + "x" + std::to_string(c.type()) + ":" +
           digest(c.data, c.total() * c.elemSize());
}

// Every entity as lines of text (binary data as digests), so two reads compare line by line.
std::vector<std::string> characterLines(const Character& ch)
{
    std::vector<std::string> out{"character " + ch.name + " feather " + std::to_string(ch.featherPixels) + " neutral " +
                                 digest(ch.neutral)};
    for (const CharacterRegion& r : ch.regions) {
        out.push_back(" region " + r.name + " " + std::to_string(r.placement.x) + "," + std::to_string(r.placement.y) +
                      "," + std::to_string(r.placement.width) + "," + std::to_string(r.placement.height) + " mask " +
                      digest(r.mask) + " muscles " + nlohmann::json(r.muscles).dump() + " states " +
                      nlohmann::json(r.states).dump());
        for (const StateSample& s : r.samples)
            out.push_back("  sample " + std::to_string(s.muscle) + "/" + std::to_string(s.state) + " " + digest(s.image) +
                          " " + provenanceKindName(s.provenance.kind) + " '" + s.provenance.file + "' clip " +
                          std::to_string(s.provenance.clip) + " frame " + std::to_string(s.provenance.frame));
    }
    const MouthShapes& m = ch.mouth;
    if (!m.area.empty())
        out.push_back(" mouth " + std::to_string(m.area.x) + "," + std::to_string(m.area.y) + "," +
                      std::to_string(m.area.width) + "," + std::to_string(m.area.height) + " mask " + digest(m.mask));
    for (const MouthShape shape : kMouthShapes)
        if (m.has(shape)) {
            const MouthDrawing& d = m.drawings[static_cast<std::size_t>(shape)];
            out.push_back("  shape " + std::string(1, shapeLetter(shape)) + " " + digest(d.image) + " " +
                          provenanceKindName(d.provenance.kind) + " '" + d.provenance.file + "' clip " +
                          std::to_string(d.provenance.clip) + " frame " + std::to_string(d.provenance.frame));
        }
    return out;
}

std::vector<std::string> takeLines(const Take& t)
{
    std::vector<std::string> out{"take " + t.name + " model " + std::to_string(t.model) + " character " +
                                 std::to_string(t.character) + " muscles " + std::to_string(t.muscles) + " fps " +
                                 std::to_string(t.fps)};
    for (const TakeFrame& f : t.frames) {
        nlohmann::json regions = nlohmann::json::array();
        for (const RegionState& r : f.regions)
            regions.push_back({r.entry, r.state, r.level, r.score, r.confidence, r.energy});
        out.push_back(" frame " + nlohmann::json(f.time).dump() + " " + nlohmann::json(f.levels).dump() +
                      (f.found ? " found " : " lost ") + regions.dump());
    }
    return out;
}

// A take's sound and cues (schema 8 on): rate, place, every sample, every cue.
std::vector<std::string> takeAudioLines(const std::optional<AudioClip>& sound, const MouthCueTrack& cues)
{
    std::vector<std::string> out;
    if (sound)
        out.push_back(" sound " + std::to_string(sound->sampleRate) + " Hz from " + nlohmann::json(sound->start).dump() +
                      " samples " + std::to_string(sound->samples.size()) + " " +
                      digest(sound->samples.data(), sound->samples.size() * sizeof(float)));
    for (const MouthCue& c : cues)
        out.push_back(" cue " + nlohmann::json(c.start).dump() + " " + nlohmann::json(c.end).dump() + " " +
                      shapeLetter(c.shape));
    return out;
}

std::vector<std::string> takeAudioLines(const Project& p, long long take)
{
    if (p.schemaVersion() < 8)
        return {};
    const TakeAudioStore audio(p.connection());
    return takeAudioLines(audio.info(take) ? std::optional<AudioClip>(audio.load(take)) : std::nullopt, audio.cues(take));
}

std::vector<std::string> snapshot(const Project& p)
{
    std::vector<std::string> out{"template " + writeTemplateJson(p.faceTemplate())};
    for (const auto& [k, v] : p.settings())
        out.push_back("setting " + k + " = " + v);
    for (const Actor& a : p.actors().list()) {
        out.push_back("actor " + a.name + " notes '" + a.notes + "'");
        for (const Session& s : p.actors().sessions(a.id)) {
            out.push_back(" session " + s.name);
            for (const Clip& c : p.clips().list(s.id)) {
                out.push_back("  clip " + c.name + " " + c.gesture + " " + c.sourceFile + " frames " +
                              std::to_string(c.video.frameCount) + " fps " + std::to_string(c.video.fps) + " " +
                              std::to_string(c.video.size.width) + "x" + std::to_string(c.video.size.height) + " bytes " +
                              std::to_string(c.mediaBytes) + " crc " + std::to_string(c.mediaCrc32) + " media " +
                              digest(p.clips().media(c.id)));
                for (const GestureRange& r : p.clips().ranges(c.id))
                    out.push_back("   range " + r.gesture + (r.kind == GestureRange::Kind::Manual ? " manual " : " auto ") +
                                  std::to_string(r.firstFrame) + "-" + std::to_string(r.peakFrame));
            }
        }
        if (const auto w = unfinishedWizardSession(p, a.id))
            out.push_back(" wizard " + w->name + " " + w->state.dump());
        for (const ModelInfo& m : p.models().list(a.id)) {
            out.push_back(" model " + m.name + " regions " + std::to_string(m.regions) + " reference " +
                          std::to_string(m.hasReference));
            // The one codec's bytes of the model: every field and every matrix.
            const EncodedModel e = encodeActorModel(p.models().load(m.id));
            out.push_back("  document " + e.document.dump());
            for (const NamedBlob& b : e.blobs)
                out.push_back("  blob " + b.name + " " + digest(b.bytes));
        }
    }
    for (const CharacterInfo& c : p.characters().list())
        for (std::string& l : characterLines(p.characters().load(c.id)))
            out.push_back(std::move(l));
    for (const TakeInfo& t : p.takes().list()) {
        for (std::string& l : takeLines(p.takes().load(t.id)))
            out.push_back(std::move(l));
        for (std::string& l : takeAudioLines(p, t.id))
            out.push_back(std::move(l));
    }
    return out;
}

// The first line where two snapshots differ, or empty.
QString difference(const std::vector<std::string>& a, const std::vector<std::string>& b)
{
    for (std::size_t i = 0; i < std::max(a.size(), b.size()); ++i) {
        const std::string x = i < a.size() ? a[i] : "(none)", y = i < b.size() ? b[i] : "(none)";
        if (x != y)
            return QString::fromStdString("line " + std::to_string(i) + ":\n  " + x.substr(0, 400) + "\n  " + y.substr(0, 400));
    }
    return {};
}

// Every table (with or without rowid) with its columns (name, type, not null, default, primary key) and its
// indexes (the implicit ones of UNIQUE and PRIMARY KEY too: uniqueness, origin and columns), and every explicit
// index, as text.
std::vector<std::string> schemaOf(Connection& c)
{
    std::vector<std::string> out;
    Statement tables(c, "SELECT type, name, tbl_name FROM sqlite_schema WHERE name NOT LIKE 'sqlite_%' ORDER BY type, name");
    while (tables.step()) {
        out.push_back(tables.getText(0) + " " + tables.getText(1) + " on " + tables.getText(2));
        if (tables.getText(0) != "table")
            continue;
        Statement wr(c, "SELECT wr FROM pragma_table_list(?1) WHERE schema = 'main'");
        if (wr.bind(1, tables.getText(1)).step() && wr.getInt(0))
            out.push_back(" without rowid");
        Statement cols(c, "SELECT name, type, \"notnull\", coalesce(dflt_value, ''), pk FROM pragma_table_info(?1) ORDER BY cid");
        cols.bind(1, tables.getText(1));
        while (cols.step())
            out.push_back(" " + cols.getText(0) + " " + cols.getText(1) + (cols.getInt(2) ? " not null" : "") +
                          " default '" + cols.getText(3) + "' pk " + std::to_string(cols.getInt(4)));
        Statement indexes(c, "SELECT l.name, l.\"unique\", l.origin, (SELECT group_concat(i.name, ',') FROM "
                             "pragma_index_info(l.name) i) FROM pragma_index_list(?1) l ORDER BY l.name");
        indexes.bind(1, tables.getText(1));
        while (indexes.step())
            out.push_back(" index " + indexes.getText(0) + (indexes.getInt(1) ? " unique" : "") + " (" +
                          indexes.getText(2) + ") on " + indexes.getText(3));
    }
    return out;
}

// Each blob of a blob table as "owner name digest", in order.
std::vector<std::string> blobRows(Connection& c, const std::string& table, const std::string& owner)
{
    std::vector<std::string> out;
    Statement s(c, "SELECT " + owner + ", name, data FROM " + table + " ORDER BY " + owner + ", name");
    while (s.step())
        out.push_back(std::to_string(s.getInt(0)) + " " + s.getText(1) + " " + digest(s.getBlob(2)));
    return out;
}

} // namespace

class TestSchema : public QObject {
    Q_OBJECT
private slots:
    void everyReleasedVersionHasAFixture()
    {
        for (int v = 1; v <= currentSchemaVersion(); ++v)
            QVERIFY2(fs::exists(fixture(v)), qPrintable(QString::fromStdString(
                         fixture(v).string() + " is missing: every released schema version needs its fixture "
                                               "(tests/data/schema/README.md says how to make one)")));
        QVERIFY2(!fs::exists(fixture(currentSchemaVersion() + 1)), "a fixture of a version this build does not know");
    }

    void fixturesHoldWhatTheySay_data()
    {
        QTest::addColumn<int>("version");
        for (int v = 1; v <= currentSchemaVersion(); ++v)
            QTest::addRow("v%d", v) << v;
    }

    // What each file holds is what tests/support/SchemaFixtures.h describes, read through this build.
    void fixturesHoldWhatTheySay()
    {
        QFETCH(int, version);
        QTemporaryDir dir;
        const fs::path file = fs::path(dir.path().toStdString()) / "old.coart";
        fs::copy_file(fixture(version), file);
        const Project p = Project::open(file, Project::Access::ReadOnly);
        QCOMPARE(p.schemaVersion(), version);
        const FaceTemplate t = test::schemaFixtureTemplate(version, sourceDir());
        QCOMPARE(writeTemplateJson(p.faceTemplate()), writeTemplateJson(t));
        const auto actors = p.actors().list();
        QCOMPARE(actors.size(), std::size_t(1));
        QCOMPARE(actors[0].notes, "fixture of schema version " + std::to_string(version));
        const auto clips = p.clips().listAll();
        QCOMPARE(clips.size(), std::size_t(1));
        QCOMPARE(clips[0].video.frameCount, 8);
        QCOMPARE(static_cast<long long>(p.clips().media(clips[0].id).size()), clips[0].mediaBytes); // checksum verified
        QCOMPARE(p.clips().ranges(clips[0].id).size(), std::size_t(2));
        // The model: its fields and its reference face (a base64 PNG in the JSON before version 5, a blob since).
        const auto models = p.models().list();
        QCOMPARE(models.size(), std::size_t(1));
        QVERIFY(models[0].hasReference);
        const ActorModel m = p.models().load(models[0].id), expected = test::schemaFixtureModel(t);
        QCOMPARE(m.regions.size(), t.regions.size());
        QCOMPARE(cv::norm(m.normalisation.reference, expected.normalisation.reference, cv::NORM_INF), 0.0);
        QCOMPARE(m.normalisation.aligner, std::string("landmarks"));
        QCOMPARE(m.report.dump(), expected.report.dump());
        for (std::size_t r = 0; r < t.regions.size(); ++r) {
            QCOMPARE(m.regions[r].region, t.regions[r].name);
            QCOMPARE(static_cast<int>(m.regions[r].dimension()), 64);
            QCOMPARE(m.regions[r].entries.size(), t.regions[r].muscles.size());
            // Version 1 as first released kept no signature norms.
            QCOMPARE(m.regions[r].entries[0].norms.size() > 0, version >= 2);
        }
        // The character, pixel for pixel, with the clip it was extracted from.
        const auto characters = p.characters().list();
        QCOMPARE(characters.size(), std::size_t(1));
        const auto expectedCharacter = characterLines(test::schemaFixtureCharacter(t, clips[0].id, version));
        QString why = difference(characterLines(p.characters().load(characters[0].id)), expectedCharacter);
        QVERIFY2(why.isEmpty(), qPrintable(why));
        // The take, with its analysis states from version 3 on.
        const auto takes = p.takes().list();
        QCOMPARE(takes.size(), std::size_t(1));
        const Take take = p.takes().load(takes[0].id);
        const auto expectedTake = takeLines(test::schemaFixtureTake(t, models[0].id, characters[0].id, version >= 3));
        why = difference(takeLines(take), expectedTake);
        QVERIFY2(why.isEmpty(), qPrintable(why));
        // From version 8 on, its sound (every sample exactly) and its cues.
        const auto expectedSound = version >= 8 ? takeAudioLines(test::schemaFixtureTakeAudio(), test::schemaFixtureTakeCues())
                                                : std::vector<std::string>{};
        why = difference(takeAudioLines(p, takes[0].id), expectedSound);
        QVERIFY2(why.isEmpty(), qPrintable(why));
        QCOMPARE(unfinishedWizardSession(p, actors[0].id).has_value(), version >= 4);
    }

    void readOnlyLeavesTheFileUnchanged_data() { fixturesHoldWhatTheySay_data(); }

    // A read-only look at an older file (coart info, analyze, export …) reads it without migrating the file.
    void readOnlyLeavesTheFileUnchanged()
    {
        QFETCH(int, version);
        QTemporaryDir dir;
        const fs::path file = fs::path(dir.path().toStdString()) / "old.coart";
        fs::copy_file(fixture(version), file);
        const std::string before = fileBytes(file);
        {
            const Project p = Project::open(file, Project::Access::ReadOnly);
            QCOMPARE(p.schemaVersion(), version);
            QCOMPARE(p.integrityCheck(), std::string("ok"));
            const ProjectInfo i = p.info();
            QCOMPARE(i.schemaVersion, version);
            QCOMPARE(i.models + i.characters + i.takes, 3LL);
            QVERIFY(i.modelBytes > 0);
            QVERIFY(!snapshot(p).empty());
            QString why;
            try {
                p.connection().exec("INSERT INTO settings (key, value) VALUES ('x', 'y')");
            } catch (const Error& e) {
                why = e.what();
            }
            QVERIFY2(why.contains("read-only") || why.contains("readonly"), qPrintable(why));
        }
        QVERIFY(fileBytes(file) == before);
        QVERIFY(!fs::exists(file.string() + "-wal") && !fs::exists(file.string() + "-shm"));
    }

    void migratesAndRoundTrips_data() { fixturesHoldWhatTheySay_data(); }

    // Read-only and read-write see the same entities; migrated, the file has a new project's tables; every entity
    // written back reads again equal, also after reopening.
    void migratesAndRoundTrips()
    {
        QFETCH(int, version);
        QTemporaryDir dir;
        const fs::path file = fs::path(dir.path().toStdString()) / "old.coart";
        fs::copy_file(fixture(version), file);
        const std::vector<std::string> readOnly = snapshot(Project::open(file, Project::Access::ReadOnly));
        std::vector<std::string> migrated;
        {
            Project p = Project::open(file);
            QCOMPARE(p.schemaVersion(), currentSchemaVersion());
            QCOMPARE(p.integrityCheck(), std::string("ok"));
            migrated = snapshot(p);
            QString why = difference(readOnly, migrated);
            QVERIFY2(why.isEmpty(), qPrintable(why));
            const std::vector<std::string> fresh = schemaOf(Project::create(fs::path(dir.path().toStdString()) / "new.coart").connection());
            why = difference(schemaOf(p.connection()), fresh);
            QVERIFY2(why.isEmpty(), qPrintable("the migrated file's schema differs from a new project's, " + why));
            // Write every entity back through this build's stores.
            const Actor ann = p.actors().list().at(0);
            for (const ModelInfo& m : p.models().list())
                QCOMPARE(p.models().save(ann.id, m.name, p.models().load(m.id)), m.id);
            for (const CharacterInfo& c : p.characters().list())
                QCOMPARE(p.characters().save(p.characters().load(c.id)), c.id);
            for (const TakeInfo& t : p.takes().list())
                QCOMPARE(p.takes().save(p.takes().load(t.id)), t.id);
            why = difference(snapshot(p), migrated);
            QVERIFY2(why.isEmpty(), qPrintable("written back: " + why));
        }
        const QString why = difference(snapshot(Project::open(file)), migrated);
        QVERIFY2(why.isEmpty(), qPrintable("reopened: " + why));
    }

    // Version 6 rebuilds the blob tables of version 5 as rowid tables with UNIQUE (owner, name): every blob moves
    // byte for byte, a name stays unique per owner, and the version-5 file itself is untouched by a read-only open.
    void version6RebuildsTheBlobTables()
    {
        QTemporaryDir dir;
        const fs::path file = fs::path(dir.path().toStdString()) / "v5.coart";
        fs::copy_file(fixture(5), file);
        std::vector<std::string> models, characters;
        {
            Connection c(file, Connection::Mode::ReadOnly);
            QCOMPARE(c.scalar("PRAGMA user_version"), 5LL);
            QCOMPARE(c.scalar("SELECT wr FROM pragma_table_list('character_blobs')"), 1LL);
            models = blobRows(c, "model_blobs", "model_id");
            characters = blobRows(c, "character_blobs", "character_id");
        }
        QVERIFY(models.size() > 10 && characters.size() == 11); // neutral, 2 masks, 8 samples
        {
            const Project readOnly = Project::open(file, Project::Access::ReadOnly);
            QCOMPARE(blobRows(readOnly.connection(), "model_blobs", "model_id"), models);
            QCOMPARE(blobRows(readOnly.connection(), "character_blobs", "character_id"), characters);
        }
        Project p = Project::open(file); // migrated through version 6 to this build's
        QCOMPARE(p.schemaVersion(), currentSchemaVersion());
        Connection& c = p.connection();
        for (const auto& [table, owner] : {std::pair<std::string, std::string>{"model_blobs", "model_id"},
                                           {"character_blobs", "character_id"}}) {
            QCOMPARE(c.scalar("SELECT wr FROM pragma_table_list('" + table + "')"), 0LL);
            QCOMPARE(c.scalar("SELECT count(*) FROM pragma_index_list('" + table + "') l WHERE l.\"unique\" AND "
                              "(SELECT group_concat(name, ',') FROM pragma_index_info(l.name)) = '" + owner + ",name'"),
                     1LL);
        }
        QCOMPARE(blobRows(c, "model_blobs", "model_id"), models);
        QCOMPARE(blobRows(c, "character_blobs", "character_id"), characters);
        QString why;
        try {
            c.exec("INSERT INTO character_blobs (character_id, name, data) SELECT character_id, name, data FROM "
                   "character_blobs LIMIT 1");
        } catch (const Error& e) {
            why = e.what();
        }
        QVERIFY2(why.contains("UNIQUE"), qPrintable(why));
    }

    // Version 7 lets a character carry mouth shapes (issue 25) and rewrites nothing: a version-6 file's documents
    // and blobs stay byte for byte. The migrated character then gains mouth shapes, which survive an edit that
    // rewrites only one state's image (the blobs its document names are kept) and a reopen.
    void version7KeepsTheDataAndCarriesMouthShapes()
    {
        QTemporaryDir dir;
        const fs::path file = fs::path(dir.path().toStdString()) / "v6.coart";
        fs::copy_file(fixture(6), file);
        std::vector<std::string> documents, characters;
        {
            Connection c(file, Connection::Mode::ReadOnly);
            QCOMPARE(c.scalar("PRAGMA user_version"), 6LL);
            Statement s(c, "SELECT document FROM characters ORDER BY id");
            while (s.step())
                documents.push_back(s.getText(0));
            characters = blobRows(c, "character_blobs", "character_id");
        }
        Project p = Project::open(file);
        QCOMPARE(p.schemaVersion(), currentSchemaVersion());
        {
            Statement s(p.connection(), "SELECT document FROM characters ORDER BY id");
            std::vector<std::string> after;
            while (s.step())
                after.push_back(s.getText(0));
            QCOMPARE(after, documents);
        }
        QCOMPARE(blobRows(p.connection(), "character_blobs", "character_id"), characters);
        const CharacterInfo fox = p.characters().list().at(0);
        Character c = p.characters().load(fox.id);
        QVERIFY(c.mouth.area.empty());
        // Give it the mouth shapes of a version-7 fixture's fox, then edit one state only.
        const FaceTemplate t = test::schemaFixtureTemplate(7, sourceDir());
        c.mouth = test::schemaFixtureCharacter(t, 0, 7).mouth;
        p.characters().save(c);
        c.regions[0].samples[0].image.setTo(cv::Scalar(1, 2, 3, 255));
        const std::string edited = c.regions[0].name;
        p.characters().save(c, [&](const std::string& blob) { return blob.starts_with("states/" + edited + "/"); });
        const auto lines = characterLines(c);
        QCOMPARE(characterLines(p.characters().load(fox.id)), lines);
        QCOMPARE(p.connection().scalar("SELECT count(*) FROM character_blobs WHERE name LIKE 'mouth/%'"), 8LL);
        QCOMPARE(characterLines(Project::open(file).characters().load(fox.id)), lines);
    }

    // Version 8 gives takes their sound and cues (issue 25) in new tables: a version-7 file's take reads the same
    // and has none; it then takes a sound and cues that survive a reopen and go with the take when it is removed.
    void version8GivesTakesTheirSound()
    {
        QTemporaryDir dir;
        const fs::path file = fs::path(dir.path().toStdString()) / "v7.coart";
        fs::copy_file(fixture(7), file);
        std::vector<std::string> before;
        {
            const Project old = Project::open(file, Project::Access::ReadOnly);
            before = takeLines(old.takes().load(old.takes().list().at(0).id));
        }
        long long take = 0;
        {
            Project p = Project::open(file);
            QCOMPARE(p.schemaVersion(), 8);
            take = p.takes().list().at(0).id;
            QCOMPARE(takeLines(p.takes().load(take)), before);
            TakeAudioStore audio(p.connection());
            QVERIFY(!audio.info(take));
            QVERIFY(audio.cues(take).empty());
            audio.replace(take, test::schemaFixtureTakeAudio());
            audio.setCues(take, test::schemaFixtureTakeCues());
        }
        Project p = Project::open(file);
        const TakeAudioStore audio(p.connection());
        QCOMPARE(takeAudioLines(p, take), takeAudioLines(test::schemaFixtureTakeAudio(), test::schemaFixtureTakeCues()));
        // Saving the take's frames again (a write-back) keeps its sound; removing the take removes both.
        QCOMPARE(p.takes().save(p.takes().load(take)), take);
        QCOMPARE(audio.info(take)->samples, 8000LL);
        p.takes().remove(take);
        QCOMPARE(p.connection().scalar("SELECT count(*) FROM take_audio"), 0LL);
        QCOMPARE(p.connection().scalar("SELECT count(*) FROM take_cues"), 0LL);
    }
};

QTEST_GUILESS_MAIN(TestSchema)
#include "test_schema.moc"
