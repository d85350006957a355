#pragma once
// Each subcommand of the flexnav program registers itself on the CLI11 app.
#include <CLI/CLI.hpp>

namespace flexnav {

void addSimulateCommand(CLI::App& app);
void addCalibrateCommand(CLI::App& app);
void addRegisterCommand(CLI::App& app);
void addDigitizeCommand(CLI::App& app);
void addFramesCommand(CLI::App& app);
void addRecordCommand(CLI::App& app);
void addInfoCommand(CLI::App& app);
void addReplayCommand(CLI::App& app);
void addImportMhaCommand(CLI::App& app);
void addPlanCommand(CLI::App& app);
void addServeIgtlCommand(CLI::App& app);
void addOrientCommands(CLI::App& app);  // orient, eval-orientation
void addStereoCommands(CLI::App& app);  // stereo-calibrate, triangulate, simulate-stereo
void addMeshInfoCommand(CLI::App& app);
void addShapeCommand(CLI::App& app);
void addDemoCommand(CLI::App& app);  // only where FlexNav is built with VTK
void addRenderCommand(CLI::App& app);  // only where FlexNav is built with VTK

}  // namespace flexnav
