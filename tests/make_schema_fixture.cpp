// Writes the project file of one schema version for tests/data/schema/ (README there says how each was made):
//   make_schema_fixture VERSION OUT.coart [SOURCE_DIR]
// SOURCE_DIR (default: $COART_SOURCE_DIR, else the working folder) is the repository, for the 16-muscle template.
#include "tests/support/SchemaFixtures.h"

#include "core/Error.h"

#include <cstdlib>
#include <iostream>
#include <string>

int main(int argc, char** argv)
{
    if (argc < 3 || argc > 4) {
        std::cerr << "usage: make_schema_fixture VERSION OUT.coart [SOURCE_DIR]\n";
        return 2;
    }
    const char* env = std::getenv("COART_SOURCE_DIR");
    const std::filesystem::path source = argc == 4 ? argv[3] : env ? env : ".";
    try {
        coart::test::writeSchemaFixture(argv[2], std::stoi(argv[1]), source);
    } catch (const std::exception& e) {
        std::cerr << "make_schema_fixture: " << e.what() << "\n";
        return 1;
    }
    return 0;
}
