// coart character — import characters into a project, list them, check a folder and render a sheet (every state
// of every region).
#include "app/coart/CharacterSource.h"
#include "app/coart/Commands.h"
#include "core/Error.h"
#include "core/io/ImageFile.h"
#include "core/io/SizeText.h"
#include "core/render/CharacterEditing.h"
#include "core/render/CharacterSheet.h"
#include "core/render/MouthShapes.h"
#include "core/render/SampleArt.h"
#include "db/CharacterEdits.h"
#include "db/ProjectEntities.h"

#include <nlohmann/json.hpp>

#include <cctype>
#include <iostream>

namespace coart::cli {

namespace {

void addSheet(CLI::App* cmd)
{
    auto* sheet = cmd->add_subcommand("sheet", "Render every state of every region of a character in a labelled grid");
    static CharacterSource source;
    static std::string out;
    source.addOptions(sheet);
    sheet->add_option("--out", out, "Output image (PNG)")->required();
    sheet->callback([] {
        const LoadedCharacter l = source.load();
        const cv::Mat image = renderCharacterSheet(l.character, l.faceTemplate);
        if (!writeImage(out, image))
            throw Error(out + ": cannot write the sheet");
        std::cout << out << ": sheet of character \"" << l.character.name << "\", " << image.cols << "x"
                  << image.rows << "\n";
    });
}

void addCheck(CLI::App* cmd)
{
    auto* check = cmd->add_subcommand("check", "Load and validate a character folder and summarise it");
    static std::string folder;
    check->add_option("FOLDER", folder, "Character folder (with manifest.json)")->required();
    check->callback([] {
        const Character c = loadCharacterFromFolder(folder);
        std::cout << folder << ": character \"" << c.name << "\", " << c.neutral.cols << "x" << c.neutral.rows
                  << ", " << c.regions.size() << " regions, " << db::characterStateCount(c) << " states, feather "
                  << c.featherPixels << " px";
        if (!c.mouth.empty())
            std::cout << ", mouth shapes " << c.mouth.letters() << (c.mouth.talks() ? "" : " (A-F needed to talk)");
        std::cout << "\n";
    });
}

void addImport(CLI::App* cmd)
{
    auto* import = cmd->add_subcommand("import", "Store a character folder in a project (replacing one of its name)");
    static std::string project, folder;
    import->add_option("PROJECT", project, "The project file (*.coart)")->required();
    import->add_option("FOLDER", folder, "Character folder (with manifest.json)")->required();
    import->callback([] {
        db::Project p = db::Project::open(project);
        // Loaded and validated against the project's template before anything is written; save() is one
        // transaction, so a failure leaves the project as it was.
        const db::StoredCharacter c = db::storeCharacter(p, loadCharacterFromFolder(folder, p.faceTemplate()));
        std::cout << project << ": " << (c.replaced ? "replaced" : "imported") << " character \"" << c.name
                  << "\" (#" << c.id << ") from " << folder << ": " << c.regions << " regions, " << c.states
                  << " states\n";
    });
}

void addList(CLI::App* cmd)
{
    auto* list = cmd->add_subcommand("list", "List the characters of a project");
    static std::string project;
    static bool asJson = false;
    list->add_option("PROJECT", project, "The project file (*.coart)")->required();
    list->add_flag("--json", asJson, "Print JSON");
    list->callback([] {
        const db::Project p = db::Project::open(project, db::Project::Access::ReadOnly);
        nlohmann::json j = nlohmann::json::array();
        for (const auto& i : p.characters().list()) {
            if (asJson)
                j.push_back({{"id", i.id}, {"name", i.name}, {"width", i.size.width}, {"height", i.size.height},
                             {"regions", i.regions}, {"states", i.samples}, {"bytes", i.bytes},
                             {"created_at", i.createdAt}});
            else
                std::cout << i.name << "\t" << i.size.width << "x" << i.size.height << "\t" << i.regions
                          << " regions\t" << i.samples << " states\t" << i.bytes << " bytes\n";
        }
        if (asJson)
            std::cout << j.dump(2) << "\n";
    });
}

/// Template muscle `name` (or its index); coart::Error listing the template's muscles otherwise.
int muscleOf(const FaceTemplate& t, const std::string& name)
{
    const int m = t.muscleIndex(name);
    if (m >= 0)
        return m;
    try {
        std::size_t used = 0;
        const int i = std::stoi(name, &used);
        if (used == name.size() && i >= 0 && i < static_cast<int>(t.muscles.size()))
            return i;
    } catch (const std::exception&) {
    }
    std::string names;
    for (const auto& mg : t.muscles)
        names += (names.empty() ? "" : ", ") + mg.name;
    throw Error("template \"" + t.name + "\" has no muscle \"" + name + "\" (it has " + names + ")");
}

long long characterId(const db::Project& p, const std::string& name)
{
    if (const auto c = p.characters().find(name))
        return c->id;
    throw Error(p.path().string() + ": no character \"" + name + "\" (the project has " + characterNames(p) + ")");
}

cv::Size parseCanvas(const std::string& text) { return parseSizeText(text, "--canvas", 1, int(kMaxArtSide)); }

void addNew(CLI::App* cmd)
{
    auto* sub = cmd->add_subcommand("new", "Create a character from a neutral image, the template's regions placed on it");
    static std::string project, name, neutral, canvas;
    sub->add_option("PROJECT", project, "The project file (*.coart)")->required();
    sub->add_option("--name", name, "The character's name")->required();
    sub->add_option("--neutral", neutral, "The neutral face (PNG, or SVG drawn at the canvas)")->required();
    sub->add_option("--canvas", canvas, "Canvas size WxH (default: the PNG's size; 512x512 for an SVG)");
    sub->callback([] {
        db::Project p = db::Project::open(project);
        if (p.characters().find(name))
            throw Error(project + ": a character \"" + name + "\" exists already");
        const cv::Size size = canvas.empty() ? cv::Size() : parseCanvas(canvas);
        const cv::Mat art = loadArt(neutral, size.empty() ? cv::Size(512, 512) : size, ui::svgRasterizer(),
                                    "character \"" + name + "\" neutral image");
        const Character c = newCharacter(name, art, size, p.faceTemplate());
        const long long id = p.characters().save(c);
        std::cout << project << ": new character \"" << name << "\" (#" << id << "), " << c.canvas().width << "x"
                  << c.canvas().height << ", " << c.regions.size() << " regions placed from template \""
                  << p.faceTemplate().name << "\"\n";
    });
}

void addRename(CLI::App* cmd)
{
    auto* sub = cmd->add_subcommand("rename", "Rename a character");
    static std::string project, name, newName;
    sub->add_option("PROJECT", project, "The project file (*.coart)")->required();
    sub->add_option("NAME", name, "The character")->required();
    sub->add_option("NEW_NAME", newName, "Its new name")->required();
    sub->callback([] {
        db::Project p = db::Project::open(project);
        db::renameEntity(p, db::EntityKind::Character, characterId(p, name), newName);
        std::cout << project << ": renamed character \"" << name << "\" to \"" << newName << "\"\n";
    });
}

void addRemove(CLI::App* cmd)
{
    auto* sub = cmd->add_subcommand("remove", "Delete a character and its art");
    static std::string project, name;
    sub->add_option("PROJECT", project, "The project file (*.coart)")->required();
    sub->add_option("NAME", name, "The character")->required();
    sub->callback([] {
        db::Project p = db::Project::open(project);
        const auto snap = db::removeEntity(p, db::EntityKind::Character, characterId(p, name));
        std::cout << project << ": removed character \"" << name << "\" (" << snap.bytes() << " bytes)\n";
    });
}

void addCopy(CLI::App* cmd)
{
    auto* sub = cmd->add_subcommand("copy", "Copy a character under a new name");
    static std::string project, name, newName;
    sub->add_option("PROJECT", project, "The project file (*.coart)")->required();
    sub->add_option("NAME", name, "The character")->required();
    sub->add_option("NEW_NAME", newName, "The copy's name")->required();
    sub->callback([] {
        db::Project p = db::Project::open(project);
        Character c = p.characters().load(characterId(p, name));
        if (p.characters().find(newName))
            throw Error(project + ": a character \"" + newName + "\" exists already");
        c.name = newName;
        const long long id = p.characters().save(c);
        std::cout << project << ": copied character \"" << name << "\" to \"" << newName << "\" (#" << id << ")\n";
    });
}

void addSetStates(CLI::App* cmd)
{
    auto* sub = cmd->add_subcommand("set-states", "Set the number of states (the discretisation) of one muscle");
    static std::string project, name, muscle;
    static int states = 0;
    sub->add_option("PROJECT", project, "The project file (*.coart)")->required();
    sub->add_option("NAME", name, "The character")->required();
    sub->add_option("--muscle", muscle, "Muscle name (or template index)")->required();
    sub->add_option("--states", states, "States, not counting neutral (>= 1)")->required();
    sub->callback([] {
        db::Project p = db::Project::open(project);
        const long long id = characterId(p, name);
        const int m = muscleOf(p.faceTemplate(), muscle);
        const std::string region = regionOfMuscle(p.characters().load(id), m).name;
        db::setMuscleStates(p, id, region, m, states);
        std::cout << project << ": character \"" << name << "\" region \"" << region << "\" muscle \"" << muscle
                  << "\": " << states << " states\n";
    });
}

void addSetSample(CLI::App* cmd)
{
    auto* sub = cmd->add_subcommand("set-sample", "Set one state's sample from a PNG or SVG file (or clear it)");
    static std::string project, name, muscle, file;
    static int state = 0;
    static bool scale = false, clear = false;
    sub->add_option("PROJECT", project, "The project file (*.coart)")->required();
    sub->add_option("NAME", name, "The character")->required();
    sub->add_option("--muscle", muscle, "Muscle name (or template index)")->required();
    sub->add_option("--state", state, "The state, 1..n")->required();
    auto* f = sub->add_option("FILE", file, "Art at the canvas size (cropped to the region) or at the region's size");
    sub->add_flag("--scale", scale, "Scale art of any other size to the region");
    sub->add_flag("--clear", clear, "Put the neutral placeholder back instead")->excludes(f);
    sub->callback([] {
        db::Project p = db::Project::open(project);
        const long long id = characterId(p, name);
        const int m = muscleOf(p.faceTemplate(), muscle);
        const Character c = p.characters().load(id);
        const CharacterRegion& region = regionOfMuscle(c, m);
        if (clear) {
            db::clearStateSample(p, id, region.name, m, state);
            std::cout << project << ": character \"" << name << "\" " << muscle << " state " << state << " cleared\n";
            return;
        }
        if (file.empty())
            throw Error("set-sample: give FILE, or --clear");
        const cv::Mat art = loadArt(file, c.canvas(), ui::svgRasterizer(), file);
        db::setStateSample(p, id, region.name, fileSample(art, c, region, m, state, scale, file));
        std::cout << project << ": character \"" << name << "\" region \"" << region.name << "\" " << muscle
                  << " state " << state << " <- " << file << "\n";
    });
}

// The twin of a drop on (or a clear of) the studio's Mouth shapes pane.
void addSetMouth(CLI::App* cmd)
{
    auto* sub = cmd->add_subcommand("set-mouth", "Set one mouth shape's drawing from a PNG or SVG file (or clear it)");
    static std::string project, name, shape, file;
    static bool scale = false, clear = false;
    sub->add_option("PROJECT", project, "The project file (*.coart)")->required();
    sub->add_option("NAME", name, "The character")->required();
    sub->add_option("--shape", shape, "The mouth shape: A-H or X (docs/lipsync.md)")->required();
    auto* f = sub->add_option("FILE", file, "Art at the canvas size (cropped to the mouth area) or at the area's size");
    sub->add_flag("--scale", scale, "Scale art of any other size to the mouth area");
    sub->add_flag("--clear", clear, "Remove the drawing instead")->excludes(f);
    sub->callback([] {
        if (shape.size() != 1)
            throw Error("--shape \"" + shape + "\" is not a mouth shape (A-H or X)");
        const MouthShape s = shapeFromLetter(static_cast<char>(std::toupper(static_cast<unsigned char>(shape[0]))));
        db::Project p = db::Project::open(project);
        const long long id = characterId(p, name);
        if (clear) {
            const Character c = db::clearMouthDrawing(p, id, s);
            std::cout << project << ": character \"" << name << "\" mouth shape " << shapeLetter(s)
                      << " cleared (mouth shapes " << (c.mouth.empty() ? std::string("none") : c.mouth.letters()) << ")\n";
            return;
        }
        if (file.empty())
            throw Error("set-mouth: give FILE, or --clear");
        Character c = p.characters().load(id);
        ensureMouthArea(c);
        const cv::Mat art = loadArt(file, c.canvas(), ui::svgRasterizer(), file);
        c = db::setMouthDrawing(p, id, s, mouthDrawingFromArt(art, c, c.mouth, scale, file));
        std::cout << project << ": character \"" << name << "\" mouth shape " << shapeLetter(s) << " <- " << file
                  << " (mouth shapes " << c.mouth.letters() << (c.mouth.talks() ? ": talks" : ": A-F needed to talk")
                  << ")\n";
    });
}

} // namespace

void addCharacterCommand(CLI::App& app)
{
    auto* cmd = app.add_subcommand("character", "Create, edit, import, list and check characters and render their sheets");
    cmd->require_subcommand(1);
    addImport(cmd);
    addList(cmd);
    addSheet(cmd);
    addCheck(cmd);
    addNew(cmd);
    addRename(cmd);
    addRemove(cmd);
    addCopy(cmd);
    addSetStates(cmd);
    addSetSample(cmd);
    addSetMouth(cmd);
    addCharacterImportLayered(cmd);
    addCharacterExtract(cmd);
}

} // namespace coart::cli
