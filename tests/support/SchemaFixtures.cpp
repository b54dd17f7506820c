#include "tests/support/SchemaFixtures.h"

#include "core/Error.h"
#include "core/Version.h"
#include "core/io/Base64.h"
#include "core/io/VideoProbe.h"
#include "core/model/TemplateJson.h"
#include "core/model/TransformSmoothing.h"
#include "core/toy/ToyFixtures.h"
#include "db/ActorStore.h"
#include "db/CharacterStore.h"
#include "db/ClipStore.h"
#include "db/MatrixBlob.h"
#include "db/Project.h"
#include "db/Schema.h"
#include "db/Sqlite.h"
#include "db/TakeAudio.h"
#include "db/WizardSessions.h"

#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <cmath>

namespace coart::test {

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

// ---- frozen SQL of the older versions, for the tables whose layout changed since -------------------------------

// A model as ModelStore wrote it in versions 1-4 (commit 66b1806): JSON columns, one row per region and entry.
// Version 1 as first released had neither the proposed template nor the signature norms.
void insertModelV1to4(db::Connection& c, int version, long long actor, const std::string& name, const ActorModel& m)
{
    json norm = {{"aligner", m.normalisation.aligner},
                 {"lighting", m.normalisation.lighting},
                 {"marker_transform", m.normalisation.markerTransform},
                 {"transform_smoothing", transformSmoothingName(m.normalisation.smoothTransform)},
                 {"canonical_size", {m.normalisation.canonicalSize.width, m.normalisation.canonicalSize.height}}};
    if (!m.normalisation.reference.empty()) {
        std::vector<unsigned char> png;
        cv::imencode(".png", m.normalisation.reference, png);
        norm["neutral_reference_png"] = encodeBase64(png);
    }
    db::Statement ins(c, version >= 2 ? "INSERT INTO models (actor_id, name, basis, template_json, normalisation_json, "
                                        "training_json, report_json, proposed_template_json, created_at) VALUES "
                                        "(?1, ?2, ?3, ?4, ?5, ?6, ?7, NULL, strftime('%Y-%m-%dT%H:%M:%SZ', 'now'))"
                                      : "INSERT INTO models (actor_id, name, basis, template_json, normalisation_json, "
                                        "training_json, report_json, created_at) VALUES "
                                        "(?1, ?2, ?3, ?4, ?5, ?6, ?7, strftime('%Y-%m-%dT%H:%M:%SZ', 'now'))");
    ins.bind(1, actor).bind(2, name).bind(3, basisKindName(m.basis)).bind(4, writeTemplateJson(m.faceTemplate));
    ins.bind(5, norm.dump()).bind(6, m.trainingParameters.dump()).bind(7, m.report.dump()).run();
    const long long modelId = c.lastInsertId();
    db::Statement reg(c, "INSERT INTO model_regions (model_id, idx, region, basis, dimension, components, "
                         "gate_threshold, gate_mean, gate_std, neutral_mean, basis_b, back_m, gram) VALUES "
                         "(?1, ?2, ?3, ?4, ?5, ?6, ?7, ?8, ?9, ?10, ?11, ?12, ?13)");
    db::Statement ent(c, version >= 2 ? "INSERT INTO model_entries (region_id, idx, name, muscles, phi, levels, norms) "
                                        "VALUES (?1, ?2, ?3, ?4, ?5, ?6, ?7)"
                                      : "INSERT INTO model_entries (region_id, idx, name, muscles, phi, levels) "
                                        "VALUES (?1, ?2, ?3, ?4, ?5, ?6)");
    for (std::size_t r = 0; r < m.regions.size(); ++r) {
        const RegionModel& rm = m.regions[r];
        reg.reset();
        reg.bind(1, modelId).bind(2, static_cast<long long>(r)).bind(3, rm.region).bind(4, basisKindName(rm.basis));
        reg.bind(5, rm.dimension()).bind(6, rm.components()).bind(7, rm.gate.threshold).bind(8, rm.gate.neutralMean);
        reg.bind(9, rm.gate.neutralStd).bindBlob(10, db::encodeVector(rm.neutralMean)).bindBlob(11, db::encodeMatrix(rm.B));
        reg.bindBlob(12, db::encodeMatrix(rm.M)).bindBlob(13, db::encodeMatrix(rm.gram)).run();
        const long long regionId = c.lastInsertId();
        for (std::size_t e = 0; e < rm.entries.size(); ++e) {
            const SignatureEntry& se = rm.entries[e];
            ent.reset();
            ent.bind(1, regionId).bind(2, static_cast<long long>(e)).bind(3, se.name).bind(4, json(se.muscles).dump());
            ent.bindBlob(5, db::encodeMatrix(se.phi)).bindBlob(6, db::encodeVector(se.levels));
            if (version >= 2)
                ent.bindBlob(7, db::encodeVector(se.norms));
            ent.run();
        }
    }
}

// A character as CharacterStore wrote it in versions 1-4 (commit 66b1806): a row per character, region and
// sample, the PNGs in columns, muscles by template index.
long long insertCharacterV1to4(db::Connection& c, const Character& ch)
{
    const auto png = [](const cv::Mat& image) {
        std::vector<std::uint8_t> out;
        cv::imencode(".png", image, out, {cv::IMWRITE_PNG_COMPRESSION, 3});
        return out;
    };
    db::Statement ins(c, "INSERT INTO characters (name, width, height, feather, neutral, created_at) VALUES "
                         "(?1, ?2, ?3, ?4, ?5, strftime('%Y-%m-%dT%H:%M:%SZ', 'now'))");
    ins.bind(1, ch.name).bind(2, ch.neutral.cols).bind(3, ch.neutral.rows).bind(4, ch.featherPixels);
    ins.bindBlob(5, png(ch.neutral)).run();
    const long long id = c.lastInsertId();
    db::Statement reg(c, "INSERT INTO character_regions (character_id, idx, name, x, y, w, h, mask, muscles, states) "
                         "VALUES (?1, ?2, ?3, ?4, ?5, ?6, ?7, ?8, ?9, ?10)");
    db::Statement smp(c, "INSERT INTO state_samples (region_id, muscle, state, image, source_kind, source_file, "
                         "source_clip, source_frame) VALUES (?1, ?2, ?3, ?4, ?5, ?6, ?7, ?8)");
    for (std::size_t r = 0; r < ch.regions.size(); ++r) {
        const CharacterRegion& cr = ch.regions[r];
        reg.reset();
        reg.bind(1, id).bind(2, static_cast<long long>(r)).bind(3, cr.name).bind(4, cr.placement.x);
        reg.bind(5, cr.placement.y).bind(6, cr.placement.width).bind(7, cr.placement.height);
        reg.bindBlob(8, png(cr.mask)).bind(9, json(cr.muscles).dump()).bind(10, json(cr.states).dump()).run();
        const long long regionId = c.lastInsertId();
        for (const StateSample& s : cr.samples) {
            smp.reset();
            smp.bind(1, regionId).bind(2, s.muscle).bind(3, s.state).bindBlob(4, png(s.image));
            smp.bind(5, provenanceKindName(s.provenance.kind)).bind(6, s.provenance.file);
            if (s.provenance.kind == SampleProvenance::Kind::Clip && s.provenance.clip > 0)
                smp.bind(7, s.provenance.clip);
            else
                smp.bindNull(7);
            smp.bind(8, s.provenance.frame).run();
        }
    }
    return id;
}

// A take as TakeStore wrote it in versions 1 and 2: levels only.
void insertTakeV1to2(db::Connection& c, const db::Take& t)
{
    db::Statement ins(c, "INSERT INTO takes (name, model_id, character_id, muscles, fps, created_at) VALUES "
                         "(?1, ?2, ?3, ?4, ?5, strftime('%Y-%m-%dT%H:%M:%SZ', 'now'))");
    ins.bind(1, t.name).bind(2, t.model).bind(3, t.character).bind(4, t.muscles).bind(5, t.fps).run();
    const long long id = c.lastInsertId();
    db::Statement f(c, "INSERT INTO take_frames (take_id, frame, time, levels) VALUES (?1, ?2, ?3, ?4)");
    for (std::size_t i = 0; i < t.frames.size(); ++i) {
        const auto& levels = t.frames[i].levels;
        f.reset();
        f.bind(1, id).bind(2, static_cast<long long>(i)).bind(3, t.frames[i].time);
        f.bindBlob(4, db::encodeVector(Eigen::Map<const Eigen::VectorXd>(levels.data(), static_cast<Eigen::Index>(levels.size()))));
        f.run();
    }
}

const json kWizardState = {{"source", "videos"}, {"aligner", "landmarks"}, {"page", "smile"}};

void compact(const fs::path& file)
{
    db::Connection c(file, db::Connection::Mode::ReadWrite);
    c.exec("PRAGMA journal_mode = DELETE");
    c.exec("PRAGMA page_size = 1024");
    c.exec("VACUUM");
    c.exec("PRAGMA journal_mode = WAL");
}

} // namespace

FaceTemplate schemaFixtureTemplate(int version, const fs::path& sourceDir)
{
    // Two regions of the template of the time, their muscles and the gestures of only those: a real template that
    // keeps the file small (the full one is ~18 KB of JSON, and a model holds a copy).
    const FaceTemplate full =
        version < 5 ? loadTemplateFile(sourceDir / "tests/data/template-16.json") : defaultTemplate();
    FaceTemplate t;
    t.name = full.name + "-eye-chin";
    t.canonicalSize = full.canonicalSize;
    std::vector<int> index(full.muscles.size(), -1);
    for (const char* name : {"eye-left", "chin"}) {
        Region r = full.regions.at(static_cast<std::size_t>(full.regionIndex(name)));
        for (int& m : r.muscles) {
            index[static_cast<std::size_t>(m)] = static_cast<int>(t.muscles.size());
            t.muscles.push_back(full.muscles[static_cast<std::size_t>(m)]);
            m = index[static_cast<std::size_t>(m)];
        }
        for (cv::Point2d& q : r.polygon)
            q = {std::round(q.x * 1000) / 1000, std::round(q.y * 1000) / 1000};
        t.regions.push_back(std::move(r));
    }
    for (Gesture g : full.gestures) {
        bool kept = true;
        for (int& m : g.muscles)
            kept = kept && (m = index[static_cast<std::size_t>(m)]) >= 0;
        if (kept)
            t.gestures.push_back(std::move(g));
    }
    validateTemplate(t);
    return t;
}

ActorModel schemaFixtureModel(const FaceTemplate& t)
{
    ActorModel m = testing::toyActorModel(t, "ann", 8, 5);
    m.report = {{"note", "schema fixture"}};
    m.normalisation.aligner = "landmarks";
    m.normalisation.canonicalSize = {40, 50};
    m.normalisation.reference = cv::Mat1b(50, 40);
    for (int y = 0; y < 50; ++y)
        for (int x = 0; x < 40; ++x)
            m.normalisation.reference.at<unsigned char>(y, x) = static_cast<unsigned char>(60 + 2 * x + y);
    return m;
}

Character schemaFixtureCharacter(const FaceTemplate& t, long long clip, int version)
{
    Character c;
    c.name = "fox";
    c.featherPixels = 3;
    c.neutral = cv::Mat(32, 32, CV_8UC4, cv::Scalar(180, 200, 220, 255));
    for (int i = 0; i < 2; ++i) {
        const Region& tr = t.regions[static_cast<std::size_t>(i == 0 ? t.regionIndex("eye-left") : t.regionIndex("chin"))];
        CharacterRegion r;
        r.name = tr.name;
        r.placement = i == 0 ? cv::Rect(4, 6, 12, 8) : cv::Rect(10, 20, 14, 10);
        r.mask = cv::Mat1b(r.placement.size(), 0);
        cv::rectangle(r.mask, cv::Rect(1, 1, r.placement.width - 2, r.placement.height - 2), 255, cv::FILLED);
        r.muscles = tr.muscles;
        r.states.assign(r.muscles.size(), 2);
        for (const int m : r.muscles)
            for (int k = 1; k <= 2; ++k) {
                StateSample s{m, k, cv::Mat(r.placement.size(), CV_8UC4, cv::Scalar(40.0 * k, 9.0 * m, 120, 255)), {}};
                if (m == r.muscles.front() && k == 1 && i == 0)
                    s.provenance = {SampleProvenance::Kind::Clip, "", clip, 3};
                else
                    s.provenance = {SampleProvenance::Kind::File, r.name + "-" + std::to_string(m) + "-" + std::to_string(k) + ".png", 0, 0};
                r.samples.push_back(std::move(s));
            }
        c.regions.push_back(std::move(r));
    }
    if (version >= 7) {
        c.mouth.area = cv::Rect(8, 18, 16, 8);
        c.mouth.mask = cv::Mat1b(c.mouth.area.size(), 0);
        cv::ellipse(c.mouth.mask, cv::Point(8, 4), cv::Size(7, 3), 0, 0, 360, 255, cv::FILLED);
        for (const char letter : std::string("ABCDEFX")) {
            const auto k = static_cast<double>(letter - 'A');
            MouthDrawing& d = c.mouth.drawings[static_cast<std::size_t>(shapeFromLetter(letter))];
            d.image = cv::Mat(c.mouth.area.size(), CV_8UC4, cv::Scalar(20.0 * k, 200 - 7.0 * k, 60, 255));
            d.provenance = letter == 'B' ? SampleProvenance{SampleProvenance::Kind::Clip, "", clip, 5}
                                         : SampleProvenance{SampleProvenance::Kind::File, std::string("mouth-") + letter + ".png", 0, 0};
        }
    }
    return c;
}

db::Take schemaFixtureTake(const FaceTemplate& t, long long model, long long character, bool analysed)
{
    db::Take take{"performance", model, character, static_cast<int>(t.muscles.size()), 30, {}};
    for (int f = 0; f < 12; ++f) {
        db::TakeFrame frame;
        frame.time = f / 30.0;
        for (std::size_t m = 0; m < t.muscles.size(); ++m)
            frame.levels.push_back(static_cast<double>((f + static_cast<int>(m)) % 5) / 4.0);
        frame.found = !analysed || f != 7;
        if (analysed)
            for (std::size_t r = 0; r < t.regions.size(); ++r)
                frame.regions.push_back({f % 2 ? 0 : -1, f % 2 ? 1 : -1, f % 2 ? 0.5 : 0.0, 0.9, 0.8, 0.01 * f});
        take.frames.push_back(std::move(frame));
    }
    return take;
}

AudioClip schemaFixtureTakeAudio()
{
    AudioClip a;
    a.sampleRate = 16000;
    a.start = 0.02;
    for (int i = 0; i < 8000; ++i)
        a.samples.push_back(static_cast<float>(std::lround(16000 * std::sin(2 * M_PI * 440 * i / 16000.0)) / 32768.0));
    return a;
}

MouthCueTrack schemaFixtureTakeCues()
{
    return {{0, 0.1, MouthShape::X}, {0.1, 0.15, MouthShape::A}, {0.15, 0.25, MouthShape::D},
            {0.25, 0.3, MouthShape::F}, {0.3, 0.4, MouthShape::X}};
}

void writeSchemaFixture(const fs::path& file, int version, const fs::path& sourceDir)
{
    if (version < 1 || version > db::currentSchemaVersion())
        throw Error("schema version " + std::to_string(version) + " is not 1.." + std::to_string(db::currentSchemaVersion()));
    if (fs::exists(file))
        throw Error(file.string() + ": already exists");
    const FaceTemplate t = schemaFixtureTemplate(version, sourceDir);
    const fs::path video = fs::path(file.string() + ".smile.mkv");
    testing::writeToyVideo(video, 8, {32, 24});
    const auto fill = [&](db::Connection& c) {
        db::ActorStore actors(c);
        const long long actor = actors.add("ann", "fixture of schema version " + std::to_string(version));
        const long long session = actors.addSession(actor, "monday");
        db::ClipStore clips(c);
        const long long clip = clips.import(session, "smile", "smile", video, probeVideo(video));
        clips.setRange({clip, "smile", db::GestureRange::Kind::Automatic, 2, 5});
        clips.setRange({clip, "smile", db::GestureRange::Kind::Manual, 1, 6});
        const ActorModel model = schemaFixtureModel(t);
        long long modelId = 0;
        if (version >= 5) {
            modelId = db::ModelStore(c).save(actor, "default", model);
        } else {
            insertModelV1to4(c, version, actor, "default", model);
            modelId = c.scalar("SELECT max(id) FROM models");
        }
        const Character fox = schemaFixtureCharacter(t, clip, version);
        const long long character = version >= 5 ? db::CharacterStore(c).save(fox) : insertCharacterV1to4(c, fox);
        const db::Take take = schemaFixtureTake(t, modelId, character, version >= 3);
        if (version >= 3) {
            const long long takeId = db::TakeStore(c).save(take);
            if (version >= 8) {
                // The sound as a recording writes it: chunk by chunk.
                const AudioClip sound = schemaFixtureTakeAudio();
                db::TakeAudioStore audio(c);
                for (std::size_t half = 0; half < 2; ++half) {
                    AudioClip part = sound;
                    part.start = sound.start + 0.25 * static_cast<double>(half);
                    part.samples.assign(sound.samples.begin() + static_cast<std::ptrdiff_t>(4000 * half),
                                        sound.samples.begin() + static_cast<std::ptrdiff_t>(4000 * (half + 1)));
                    audio.append(takeId, part);
                }
                audio.setCues(takeId, schemaFixtureTakeCues());
            }
        } else {
            insertTakeV1to2(c, take);
        }
        if (version >= 4)
            db::Statement(c, "UPDATE sessions SET wizard_state = ?1 WHERE id = ?2").bind(1, kWizardState.dump()).bind(2, session).run();
    };
    try {
        if (version == db::currentSchemaVersion()) {
            db::Project p = db::Project::create(file, t);
            db::Transaction tx(p.connection());
            fill(p.connection());
            tx.commit();
        } else {
            db::Connection c(file, db::Connection::Mode::ReadWriteCreate);
            c.exec("PRAGMA journal_mode = WAL");
            c.exec("PRAGMA foreign_keys = ON");
            db::Transaction tx(c);
            c.exec("PRAGMA application_id = " + std::to_string(db::kApplicationId));
            db::migrate(c, 0, version);
            db::Statement meta(c, "INSERT INTO meta (key, value) VALUES (?1, ?2)");
            meta.bind(1, "created_at").bind(2, "2026-12-21T00:00:00Z").run();
            meta.reset();
            meta.bind(1, "created_by").bind(2, std::string("tests/make_schema_fixture (coart ") + kVersion +
                                                   ", frozen DDL of schema version " + std::to_string(version) + ")");
            meta.run();
            db::Statement(c, "INSERT INTO templates (id, name, json) VALUES (1, ?1, ?2)")
                .bind(1, t.name)
                .bind(2, writeTemplateJson(t))
                .run();
            fill(c);
            tx.commit();
        }
        fs::remove(video);
        compact(file);
    } catch (...) {
        std::error_code ec;
        for (const fs::path& f : {video, file, fs::path(file.string() + "-wal"), fs::path(file.string() + "-shm")})
            fs::remove(f, ec);
        throw;
    }
}

} // namespace coart::test
