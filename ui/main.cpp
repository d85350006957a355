// flexnav: the FlexNav command line. Every subcommand exits 0 on success and 1 with one line on
// stderr on bad input.
#include <iostream>

#include "io/files/input_paths.h"
#include "ui/commands.h"
#include "ui/option_rules.h"
#ifdef FLEXNAV_WITH_VTK
#include "ui/display_check.h"
#endif

int main(int argc, char** argv) {
  CLI::App app{"FlexNav: navigation of a flexible endoscope from a chain of MEMS IMUs"};
  app.require_subcommand(1);
  app.set_version_flag("--version", "flexnav " FLEXNAV_VERSION);  // CMakeLists.txt project() VERSION
  flexnav::addSimulateCommand(app);
  flexnav::addCalibrateCommand(app);
  flexnav::addRegisterCommand(app);
  flexnav::addDigitizeCommand(app);
  flexnav::addFramesCommand(app);
  flexnav::addRecordCommand(app);
  flexnav::addInfoCommand(app);
  flexnav::addReplayCommand(app);
  flexnav::addImportMhaCommand(app);
  flexnav::addPlanCommand(app);
  flexnav::addServeIgtlCommand(app);
  flexnav::addOrientCommands(app);
  flexnav::addStereoCommands(app);
  flexnav::addShapeCommand(app);
  flexnav::addMeshInfoCommand(app);
#ifdef FLEXNAV_WITH_VTK
  flexnav::rememberArguments(argc, argv);  // the demo may re-run itself under xvfb-run
  flexnav::addDemoCommand(app);
  flexnav::addRenderCommand(app);
#endif
  flexnav::applyOptionRules(app);
  flexnav::guardInputs(true);  // no output of a run replaces one of its inputs
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::cerr << "flexnav: error: " << e.what() << " (see --help)\n";
    return e.get_exit_code();
  } catch (const std::exception& e) {
    std::cerr << "flexnav: error: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
