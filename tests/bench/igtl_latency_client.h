#pragma once
// The benchmark's OpenIGTLink client in a process of its own, as 3D Slicer is: the benchmark
// executable started again with `--client PORT` (fork + exec) connects with the OpenIGTLink
// library, notes when each state's last message (its ShapeQuality STATUS) is in, and once the
// server closes writes what it noted to its stdout, a pipe to the benchmark.
#include <cstdint>
#include <string>
#include <sys/types.h>
#include <vector>

namespace flexnav::bench {

/// One state as the client got it.
struct ClientReceipt {
  std::uint64_t unix_us = 0;     // the state's header time: which state it was
  std::int64_t first_ns = 0;     // CLOCK_MONOTONIC (the benchmark's steady_clock) when its first message was read
  std::int64_t received_ns = 0;  // and its last
};

/// The client's side: runs until the server closes, then prints a line "UNIX_US FIRST_NS RECEIVED_NS" per state; the exit status.
int runLatencyClient(int port);

/// The benchmark's side: the client process, started at once.
class LatencyClientProcess {
 public:
  LatencyClientProcess(const std::string& executable, int port);
  ~LatencyClientProcess();
  LatencyClientProcess(const LatencyClientProcess&) = delete;
  LatencyClientProcess& operator=(const LatencyClientProcess&) = delete;

  /// Once the server has closed: what the client got, read until it exits (throws if it failed).
  std::vector<ClientReceipt> finish();

 private:
  pid_t pid_ = -1;
  int from_client_ = -1;
};

}  // namespace flexnav::bench
