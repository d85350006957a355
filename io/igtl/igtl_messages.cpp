#include "io/igtl/igtl_messages.h"

#include <stdexcept>

#include <igtlPolyDataMessage.h>
#include <igtlStatusMessage.h>
#include <igtlTimeStamp.h>
#include <igtlTrackingDataMessage.h>
#include <igtlTransformMessage.h>

#include "io/files/text_format.h"

namespace flexnav {

namespace {

void stamp(igtl::MessageBase* message, const std::string& name, std::uint64_t unix_us) {
  message->SetDeviceName(name.c_str());
  igtl::TimeStamp::Pointer time = igtl::TimeStamp::New();
  time->SetTime(static_cast<igtlUint32>(unix_us / 1000000), static_cast<igtlUint32>(unix_us % 1000000 * 1000));
  message->SetTimeStamp(time);
}

void appendPacked(IgtlBytes& out, igtl::MessageBase* message) {
  message->Pack();
  const auto* bytes = static_cast<const std::uint8_t*>(message->GetPackPointer());
  out.insert(out.end(), bytes, bytes + message->GetPackSize());
}

void toIgtl(const Eigen::Matrix4d& pose, igtl::Matrix4x4& m) {
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) m[r][c] = static_cast<float>(pose(r, c));
}

}  // namespace

void checkIgtlName(const std::string& name, const std::string& what) {
  if (name.empty() || name.size() > kIgtlNameLength)
    throw std::invalid_argument(what + " '" + name + "': an OpenIGTLink name has 1 to 20 characters");
}

void appendTransform(IgtlBytes& out, const std::string& name, const Eigen::Matrix4d& pose, std::uint64_t unix_us) {
  igtl::TransformMessage::Pointer message = igtl::TransformMessage::New();
  stamp(message, name, unix_us);
  igtl::Matrix4x4 m;
  toIgtl(pose, m);
  message->SetMatrix(m);
  appendPacked(out, message);
}

void appendTrackingData(IgtlBytes& out, const std::string& name,
                        const std::vector<std::pair<std::string, Eigen::Matrix4d>>& elements, std::uint64_t unix_us) {
  igtl::TrackingDataMessage::Pointer message = igtl::TrackingDataMessage::New();
  stamp(message, name, unix_us);
  for (const auto& [element_name, pose] : elements) {
    igtl::TrackingDataElement::Pointer element = igtl::TrackingDataElement::New();
    element->SetName(element_name.c_str());
    element->SetType(igtl::TrackingDataElement::TYPE_6D);
    igtl::Matrix4x4 m;
    toIgtl(pose, m);
    element->SetMatrix(m);
    message->AddTrackingDataElement(element);
  }
  appendPacked(out, message);
}

void appendCentreline(IgtlBytes& out, const std::string& name, const std::vector<CentrelineSample>& centreline,
                      std::uint64_t unix_us) {
  igtl::PolyDataMessage::Pointer message = igtl::PolyDataMessage::New();
  stamp(message, name, unix_us);
  igtl::PolyDataPointArray::Pointer points = igtl::PolyDataPointArray::New();
  std::vector<igtlFloat32> arcs;
  std::vector<igtlUint32> line;
  for (const CentrelineSample& sample : centreline) {
    const Eigen::Vector3f p = sample.position_mm.cast<float>();
    points->AddPoint(p.x(), p.y(), p.z());
    line.push_back(static_cast<igtlUint32>(line.size()));
    arcs.push_back(static_cast<igtlFloat32>(sample.arc_mm));
  }
  igtl::PolyDataCellArray::Pointer lines = igtl::PolyDataCellArray::New();
  if (!line.empty()) lines->AddCell(static_cast<int>(line.size()), line.data());
  igtl::PolyDataAttribute::Pointer arc = igtl::PolyDataAttribute::New();
  arc->SetType(igtl::PolyDataAttribute::POINT_SCALAR);
  arc->SetName("ArcLength");
  arc->SetSize(static_cast<igtlUint32>(arcs.size()));
  if (!arcs.empty()) arc->SetData(arcs.data());
  message->SetPoints(points);
  message->SetLines(lines);
  message->AddAttribute(arc);
  appendPacked(out, message);
}

void appendStatus(IgtlBytes& out, const std::string& name, IgtlStatusCode code, const std::string& text,
                  std::uint64_t unix_us, std::int64_t subcode) {
  igtl::StatusMessage::Pointer message = igtl::StatusMessage::New();
  stamp(message, name, unix_us);
  message->SetCode(static_cast<int>(code));
  message->SetSubCode(subcode);
  message->SetStatusString(text.c_str());
  appendPacked(out, message);
}

std::string sensorTransformName(std::size_t index) { return formatted("Sensor%02zuToTracker", index); }

}  // namespace flexnav
