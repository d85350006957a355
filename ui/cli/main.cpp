// flexnav: the FlexNav command line. Every subcommand exits 0 on success and 1 with one line on
// stderr on bad input; a long one stopped by SIGINT or SIGTERM exits 128 + the signal, with one
// line, its temporary files removed (record and serve-igtl end normally on them: exit 0).
#include <iostream>

#include "io/files/input_paths.h"
#include "io/process/stop_request.h"
#include "ui/cli/command_index.h"
#include "ui/cli/commands.h"
#include "ui/cli/option_rules.h"
#ifdef FLEXNAV_WITH_VTK
#include "ui/render/display_check.h"
#endif

namespace {

int runCommand(CLI::App& app, int argc, char** argv) {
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
  } catch (const flexnav::StopRequested& e) {
    std::cerr << "flexnav: error: " << e.what() << "\n";
    return 128 + e.signal();
  } catch (const std::exception& e) {
    std::cerr << "flexnav: error: " << e.what() << "\n";
    return 1;
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  flexnav::installStopHandlers();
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
  flexnav::addDemoCommand(app);
  flexnav::addRenderCommand(app);
#endif
  flexnav::applyOptionRules(app);
  flexnav::applyCommandIndex(app);
  flexnav::guardInputs(true);  // no output of a run replaces one of its inputs
  const int status = runCommand(app, argc, argv);
#ifdef FLEXNAV_WITH_VTK
  flexnav::endVirtualDisplay();  // the X server this run started, if it started one
#endif
  flexnav::cancelStopBackstop();  // the run has cleaned up after itself
  return status;
}
