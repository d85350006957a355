#pragma once
// A tracker's server made with the OpenIGTLink library only (as PlusServer is): accepts one
// client at a time and sends it a moving tool pose as TRANSFORM every `period_ms`, stamped with
// the time it stands for, among other tools' transforms that the client must pass over. A hostile
// tracker changes the tool's k-th matrix or stamp before it is sent (`lie`).
#include <atomic>
#include <chrono>
#include <functional>
#include <limits>
#include <stdexcept>
#include <string>
#include <thread>

#include <igtlServerSocket.h>
#include <igtlTimeStamp.h>
#include <igtlTransformMessage.h>

#include "core/common/samples.h"

namespace flexnav::testing {

/// Changes the tool's `k`-th TRANSFORM (from 0) before it goes out: its matrix, its stamp (Unix s).
using IgtlPoseLie = std::function<void(int k, igtl::Matrix4x4& matrix, double& stamp_s)>;

/// Every `every`-th TRANSFORM lies, by turns: a zero matrix (Eigen would call it a 180 deg turn
/// about x), one scaled 1000x, a translation of 3.4e38 mm, a NaN, a stamp 3 years ahead.
inline IgtlPoseLie cyclingLies(int every) {
  return [every](int k, igtl::Matrix4x4& m, double& stamp_s) {
    if (every <= 0 || k % every != every - 1) return;
    switch ((k / every) % 5) {
      case 0:
        for (int i = 0; i < 3; ++i)
          for (int j = 0; j < 3; ++j) m[i][j] = 0.0f;
        break;
      case 1:
        for (int i = 0; i < 3; ++i)
          for (int j = 0; j < 3; ++j) m[i][j] *= 1000.0f;
        break;
      case 2: m[1][3] = 3.4e38f; break;
      case 3: m[2][3] = std::numeric_limits<float>::quiet_NaN(); break;
      default: stamp_s += 3 * 365 * 86400.0;
    }
  };
}

class IgtlPoseSender {
 public:
  /// `pose_at(unix_s)`: the tool's pose at that time.
  IgtlPoseSender(std::string name, std::function<Pose(double)> pose_at, int period_ms = 5, IgtlPoseLie lie = {})
      : name_(std::move(name)), pose_at_(std::move(pose_at)), period_ms_(period_ms), lie_(std::move(lie)),
        server_(igtl::ServerSocket::New()) {
    if (server_->CreateServer(0) != 0) throw std::runtime_error("no OpenIGTLink test server");
    port_ = server_->GetServerPort();
    thread_ = std::thread([this] { run(); });
  }
  ~IgtlPoseSender() {
    stop_ = true;
    thread_.join();
    server_->CloseSocket();
  }

  int port() const { return port_; }
  int sent() const { return sent_; }
  int clients() const { return clients_; }
  /// Closes the connection of the client now served (it must reconnect).
  void dropClient() { drop_ = true; }

 private:
  void run() {
    while (!stop_) {
      igtl::ClientSocket::Pointer client = server_->WaitForConnection(50);
      if (!client) continue;
      ++clients_;
      while (!stop_ && !drop_ && sendOne(client, name_) && sendOne(client, "StylusToTracker"))
        std::this_thread::sleep_for(std::chrono::milliseconds(period_ms_));
      drop_ = false;
      client->CloseSocket();
    }
  }

  bool sendOne(igtl::ClientSocket::Pointer& client, const std::string& name) {
    const double now_s = std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch()).count();
    const Pose pose = name == name_ ? pose_at_(now_s) : Pose{{1e4, 0, 0}, {}};
    igtl::TransformMessage::Pointer message = igtl::TransformMessage::New();
    message->SetDeviceName(name.c_str());
    igtl::Matrix4x4 m;
    const Eigen::Matrix3d r = pose.orientation.toRotationMatrix();
    for (int i = 0; i < 4; ++i)
      for (int j = 0; j < 4; ++j) m[i][j] = i < 3 && j < 3 ? r(i, j) : (j == 3 && i < 3 ? pose.position_mm[i] : (i == j));
    double stamp_s = now_s;
    if (lie_ && name == name_) lie_(sent_, m, stamp_s);
    igtl::TimeStamp::Pointer stamp = igtl::TimeStamp::New();
    stamp->SetTime(stamp_s);
    message->SetTimeStamp(stamp);
    message->SetMatrix(m);
    message->Pack();
    if (client->Send(message->GetPackPointer(), message->GetPackSize()) == 0) return false;
    if (name == name_) ++sent_;
    return true;
  }

  std::string name_;
  std::function<Pose(double)> pose_at_;
  int period_ms_;
  IgtlPoseLie lie_;
  igtl::ServerSocket::Pointer server_;
  int port_ = 0;
  std::atomic<int> sent_{0}, clients_{0};
  std::atomic<bool> stop_{false}, drop_{false};
  std::thread thread_;
};

}  // namespace flexnav::testing
