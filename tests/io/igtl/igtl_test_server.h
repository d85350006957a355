#pragma once
// A tracker's server made with the OpenIGTLink library only (as PlusServer is): accepts one
// client at a time and sends it a moving tool pose as TRANSFORM every `period_ms`, stamped with
// the time it stands for, among other tools' transforms that the client must pass over.
#include <atomic>
#include <chrono>
#include <functional>
#include <stdexcept>
#include <string>
#include <thread>

#include <igtlServerSocket.h>
#include <igtlTimeStamp.h>
#include <igtlTransformMessage.h>

#include "core/common/samples.h"

namespace flexnav::testing {

class IgtlPoseSender {
 public:
  /// `pose_at(unix_s)`: the tool's pose at that time.
  IgtlPoseSender(std::string name, std::function<Pose(double)> pose_at, int period_ms = 5)
      : name_(std::move(name)), pose_at_(std::move(pose_at)), period_ms_(period_ms), server_(igtl::ServerSocket::New()) {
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
    igtl::TimeStamp::Pointer stamp = igtl::TimeStamp::New();
    stamp->SetTime(now_s);
    message->SetTimeStamp(stamp);
    igtl::Matrix4x4 m;
    const Eigen::Matrix3d r = pose.orientation.toRotationMatrix();
    for (int i = 0; i < 4; ++i)
      for (int j = 0; j < 4; ++j) m[i][j] = i < 3 && j < 3 ? r(i, j) : (j == 3 && i < 3 ? pose.position_mm[i] : (i == j));
    message->SetMatrix(m);
    message->Pack();
    if (client->Send(message->GetPackPointer(), message->GetPackSize()) == 0) return false;
    if (name == name_) ++sent_;
    return true;
  }

  std::string name_;
  std::function<Pose(double)> pose_at_;
  int period_ms_;
  igtl::ServerSocket::Pointer server_;
  int port_ = 0;
  std::atomic<int> sent_{0}, clients_{0};
  std::atomic<bool> stop_{false}, drop_{false};
  std::thread thread_;
};

}  // namespace flexnav::testing
