#pragma once
// DataPaths — where the programs find what they ship with: the bundled characters, the default template, the
// example project, the documentation and dlib's landmark model. The one place that knows the layout.
//
// Everything is found from the running executable, never from the working directory: a program in PREFIX/bin
// reads PREFIX/share/coart-studio (and PREFIX/share/doc/coart-studio), wherever PREFIX is — /usr from the .deb,
// /usr/local from `cmake --install`, a DESTDIR staging folder in the install test. The build tree has the same
// layout: the configure step makes build/share/coart-studio/characters a link to the source tree's characters/
// (cmake/CoartInstall.cmake), so build/bin/coart and the tests in build/tests read the sources, and files made at
// build time (the template JSON, the example project) land beside it.
#include <filesystem>
#include <string>

namespace coart {

/// The folder of the running executable (/proc/self/exe, symbolic links resolved). Throws coart::Error when the
/// kernel does not say (no /proc).
std::filesystem::path executableDir();

/// The installation prefix: the parent of executableDir() (PREFIX/bin → PREFIX; build/bin, build/tests → build).
std::filesystem::path installPrefix();

/// PREFIX/share/coart-studio: the data folder (characters/, templates/, example/).
std::filesystem::path dataDir();

/// PREFIX/share/doc/coart-studio: README, CHANGELOG and docs/ (user guide, CLI reference, file formats).
std::filesystem::path docDir();

/// The bundled character `name`'s folder, dataDir()/characters/NAME (it may not exist: callers say so).
std::filesystem::path bundledCharacterDir(const std::string& name);

/// The default template as JSON, dataDir()/templates/default.json (written at build time by `coart template`).
std::filesystem::path defaultTemplateFile();

/// The example project installed with the package, dataDir()/example/example.coart (made at build time by
/// `coart demo`); it may be absent from a build that did not make it.
std::filesystem::path exampleProjectFile();

/// dlib's 68-point landmark model (Debian's libdlib-data): $COART_DLIB_MODEL if set and non-empty, else
/// PREFIX/share/dlib/shape_predictor_68_face_landmarks.dat when that file exists (an install into /usr, or a
/// prefix that ships its own copy), else the file found when the program was configured (COART_DLIB_MODEL_PATH:
/// /usr/share/dlib/… on Debian). The path is returned whether or not the file exists; the landmarker names it
/// when it is missing.
std::string dlibModelPath();

} // namespace coart
