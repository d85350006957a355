#pragma once
// A client made with the OpenIGTLink library only (none of FlexNav's own socket or message code),
// as 3D Slicer's is: connects over loopback and unpacks what comes.
#include <cstdint>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include <igtlClientSocket.h>
#include <igtlMessageHeader.h>
#include <igtlPolyDataMessage.h>
#include <igtlStatusMessage.h>
#include <igtlTrackingDataMessage.h>
#include <igtlTransformMessage.h>

namespace flexnav::testing {

struct IgtlMessage {
  std::string type, name;
  double time_s = 0.0;
  std::uint64_t time_us = 0;  // the header time to the microsecond (a double of Unix seconds holds only ~0.2 us)
  igtl::TransformMessage::Pointer transform;
  igtl::TrackingDataMessage::Pointer tdata;
  igtl::PolyDataMessage::Pointer polydata;
  igtl::StatusMessage::Pointer status;
};

class IgtlTestClient {
 public:
  explicit IgtlTestClient(int port, int receive_timeout_ms = 3000) : socket_(igtl::ClientSocket::New()) {
    if (socket_->ConnectToServer("127.0.0.1", port) != 0) throw std::runtime_error("no connection");
    socket_->SetReceiveTimeout(receive_timeout_ms);
  }
  ~IgtlTestClient() { socket_->CloseSocket(); }

  /// The next message, unpacked with CRC check; throws when none comes in time.
  IgtlMessage next() {
    igtl::MessageHeader::Pointer header = igtl::MessageHeader::New();
    header->InitPack();
    if (socket_->Receive(header->GetPackPointer(), header->GetPackSize()) != header->GetPackSize())
      throw std::runtime_error("no message");
    header->Unpack();
    IgtlMessage m;
    m.type = header->GetDeviceType();
    m.name = header->GetDeviceName();
    igtl::TimeStamp::Pointer ts = igtl::TimeStamp::New();
    header->GetTimeStamp(ts);
    m.time_s = ts->GetTimeStamp();
    igtlUint32 seconds = 0, nanoseconds = 0;
    ts->GetTimeStamp(&seconds, &nanoseconds);
    m.time_us = std::uint64_t{seconds} * 1000000u + (nanoseconds + 500u) / 1000u;
    igtl::MessageBase::Pointer body = bodyFor(m);
    body->SetMessageHeader(header);
    body->AllocatePack();
    if (socket_->Receive(body->GetPackBodyPointer(), body->GetPackBodySize()) != body->GetPackBodySize())
      throw std::runtime_error("message cut short");
    if (!(body->Unpack(1) & igtl::MessageHeader::UNPACK_BODY)) throw std::runtime_error("bad message body (CRC)");
    return m;
  }

  /// The next message of `type` (others passed over).
  IgtlMessage nextOf(const std::string& type, int limit = 100000) {
    for (int i = 0; i < limit; ++i) {
      IgtlMessage m = next();
      if (m.type == type) return m;
    }
    throw std::runtime_error("no " + type);
  }

  void send(igtl::MessageBase* message) {
    message->Pack();
    socket_->Send(message->GetPackPointer(), message->GetPackSize());
  }
  /// Bytes as they are (a message altered after packing).
  void sendBytes(const std::vector<std::uint8_t>& bytes) { socket_->Send(bytes.data(), bytes.size()); }

 private:
  igtl::MessageBase::Pointer bodyFor(IgtlMessage& m) {
    if (m.type == "TRANSFORM") return (m.transform = igtl::TransformMessage::New()).GetPointer();
    if (m.type == "TDATA") return (m.tdata = igtl::TrackingDataMessage::New()).GetPointer();
    if (m.type == "POLYDATA") return (m.polydata = igtl::PolyDataMessage::New()).GetPointer();
    if (m.type == "STATUS") return (m.status = igtl::StatusMessage::New()).GetPointer();
    igtl::MessageBase::Pointer other = igtl::MessageBase::New();
    return other;
  }

  igtl::ClientSocket::Pointer socket_;
};

}  // namespace flexnav::testing
