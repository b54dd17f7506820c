#pragma once
// Each `coart` subcommand registers itself on the CLI11 app through one of these; its callback throws
// coart::Error for bad input, which main() turns into a one-line message and exit code 1.
#include <CLI/CLI.hpp>

namespace coart::cli {

void addTemplateCommand(CLI::App& app);
void addDemoCommand(CLI::App& app);
void addTrainCommand(CLI::App& app);
void addAnalyzeCommand(CLI::App& app);
void addEvalCommand(CLI::App& app);
void addSynthCommand(CLI::App& app);
void addAlignCommand(CLI::App& app);
void addCharacterCommand(CLI::App& app);
// `coart character import-layered` and `coart character extract`, registered by addCharacterCommand.
void addCharacterImportLayered(CLI::App* character);
void addCharacterExtract(CLI::App* character);
void addRenderCommand(CLI::App& app);
void addNewCommand(CLI::App& app);
void addInfoCommand(CLI::App& app);
void addExportCommand(CLI::App& app);
void addImportCommand(CLI::App& app);
void addOscMappingCommand(CLI::App& app);
void addTakeCommand(CLI::App& app);
void addSessionCommand(CLI::App& app);
void addLipsyncCommand(CLI::App& app);

} // namespace coart::cli
