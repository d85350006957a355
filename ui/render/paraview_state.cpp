#include "ui/render/paraview_state.h"

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>

#include "io/files/text_format.h"
#include "ui/common/resource_paths.h"

extern char** environ;

namespace flexnav {

namespace {

// The plugin as the build puts it: lib/FlexNav/FlexNav.so beside the program's bin/.
std::string pluginBesideProgram() {
  char self[4096];
  const ssize_t n = ::readlink("/proc/self/exe", self, sizeof self - 1);
  if (n <= 0) return "";
  self[n] = '\0';
  const std::filesystem::path plugin = std::filesystem::path(self).parent_path().parent_path() / "lib" / "FlexNav" / "FlexNav.so";
  return std::filesystem::exists(plugin) ? plugin.string() : "";
}

std::vector<std::string> sceneArguments(const ParaViewScene& s, const std::string& plugin) {
  std::vector<std::string> args = {"pvpython", resourcePath("paraview/flexnav_scene.py"), "--plugin", plugin,
                                   "--recording", s.recording, "--time", formatted("%g", s.time_s),
                                   "--state", s.state, "--screenshot", s.screenshot};
  for (const std::string& m : s.meshes) args.insert(args.end(), {"--mesh", m});
  for (const std::string& b : s.bodies) args.insert(args.end(), {"--body", b});
  if (!s.plan.empty()) args.insert(args.end(), {"--plan", s.plan});
  if (!s.transform.empty()) args.insert(args.end(), {"--transform", s.transform});
  return args;
}

// Runs `args` with stdout and stderr into `log`; its exit status, or -1 when it could not start.
int run(const std::vector<std::string>& args, const std::string& log) {
  posix_spawn_file_actions_t files;
  posix_spawn_file_actions_init(&files);
  posix_spawn_file_actions_addopen(&files, STDOUT_FILENO, log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_adddup2(&files, STDOUT_FILENO, STDERR_FILENO);
  std::vector<char*> argv;
  for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  pid_t pid = 0;
  const int started = posix_spawnp(&pid, argv[0], &files, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&files);
  if (started != 0) return -1;
  int status = 0;
  if (::waitpid(pid, &status, 0) < 0) return -1;
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

}  // namespace

std::string writeParaViewState(const ParaViewScene& scene) {
  const std::string plugin = pluginBesideProgram();
  if (plugin.empty()) return "the ParaView plugin is not built beside this program (./flexnav.sh build builds it)";
  const int status = run(sceneArguments(scene, plugin), scene.log);
  if (status == -1) return "pvpython could not be started (Debian: paraview and python3-paraview)";
  if (status != 0 || !std::filesystem::exists(scene.state)) return "pvpython failed, see " + scene.log;
  return "";
}

}  // namespace flexnav
