#include "tests/bench/igtl_latency_client.h"

#include <chrono>
#include <cstdio>
#include <stdexcept>

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include "tests/io/igtl/igtl_test_client.h"

namespace flexnav::bench {

int runLatencyClient(int port) {
  std::vector<ClientReceipt> got;
  got.reserve(1 << 16);
  try {
    flexnav::testing::IgtlTestClient client(port, 5000);
    std::int64_t first_ns = 0;
    for (;;) {
      const flexnav::testing::IgtlMessage m = client.next();
      const std::int64_t now_ns =
          std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::steady_clock::now().time_since_epoch()).count();
      if (m.name == "Sensor00ToTracker") first_ns = now_ns;  // a state's first message
      if (m.type == "STATUS" && m.name == "ShapeQuality") got.push_back({m.time_us, first_ns, now_ns});
    }
  } catch (const std::exception&) {  // the server closed (or never answered: nothing got)
  }
  for (const ClientReceipt& r : got)
    std::printf("%llu %lld %lld\n", static_cast<unsigned long long>(r.unix_us), static_cast<long long>(r.first_ns),
                static_cast<long long>(r.received_ns));
  return 0;
}

LatencyClientProcess::LatencyClientProcess(const std::string& executable, int port) {
  int fds[2];
  if (::pipe(fds) != 0) throw std::runtime_error("no pipe for the client");
  const std::string port_text = std::to_string(port);
  pid_ = ::fork();
  if (pid_ < 0) throw std::runtime_error("cannot start the client");
  if (pid_ == 0) {
    ::dup2(fds[1], STDOUT_FILENO);
    // Nothing else of the benchmark's: a pseudo-terminal's end held open here would never hang up.
    ::close_range(STDERR_FILENO + 1, ~0u, 0);
    ::execl(executable.c_str(), executable.c_str(), "--client", port_text.c_str(), static_cast<char*>(nullptr));
    ::_exit(127);
  }
  ::close(fds[1]);
  from_client_ = fds[0];
}

LatencyClientProcess::~LatencyClientProcess() {
  if (from_client_ >= 0) ::close(from_client_);
  if (pid_ <= 0) return;
  ::kill(pid_, SIGTERM);  // not finished: the benchmark failed, and the server may still hold it
  ::waitpid(pid_, nullptr, 0);
}

std::vector<ClientReceipt> LatencyClientProcess::finish() {
  std::FILE* in = ::fdopen(from_client_, "r");
  from_client_ = -1;
  std::vector<ClientReceipt> got;
  unsigned long long unix_us = 0;
  long long first_ns = 0, received_ns = 0;
  while (std::fscanf(in, "%llu %lld %lld", &unix_us, &first_ns, &received_ns) == 3) got.push_back({unix_us, first_ns, received_ns});
  std::fclose(in);
  int status = 0;
  ::waitpid(pid_, &status, 0);
  pid_ = -1;
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) throw std::runtime_error("the client process failed");
  return got;
}

}  // namespace flexnav::bench
