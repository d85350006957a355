#pragma once
// FlexNav's state as OpenIGTLink messages (protocol version 2, packed by Debian's OpenIGTLink 1.11):
// TRANSFORM per pose, TDATA with every sensor as one element, POLYDATA for the centreline (one
// polyline, point scalar `ArcLength` in mm), STATUS for the stream's health. Names longer than
// the header's 20 characters are refused, not cut (a client would map the cut name to no node).
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "core/shape/shape_reconstructor.h"

namespace flexnav {

constexpr std::size_t kIgtlNameLength = 20;

/// Bytes of one or more whole messages, ready to send.
using IgtlBytes = std::vector<std::uint8_t>;

/// Throws std::invalid_argument naming `what` for an empty name or one over 20 characters.
void checkIgtlName(const std::string& name, const std::string& what);

/// The messages are stamped `unix_us` (microseconds since 1970) in their headers.
void appendTransform(IgtlBytes& out, const std::string& name, const Eigen::Matrix4d& pose, std::uint64_t unix_us);
void appendTrackingData(IgtlBytes& out, const std::string& name,
                        const std::vector<std::pair<std::string, Eigen::Matrix4d>>& elements, std::uint64_t unix_us);
void appendCentreline(IgtlBytes& out, const std::string& name, const std::vector<CentrelineSample>& centreline,
                      std::uint64_t unix_us);

/// STATUS codes as OpenIGTLink numbers them (igtlStatusMessage.h): OK; a generic error, for data
/// sent but not to be trusted (the text says why); a device not ready (no data coming).
enum class IgtlStatusCode { kOk = 1, kError = 2, kNotReady = 13 };
void appendStatus(IgtlBytes& out, const std::string& name, IgtlStatusCode code, const std::string& text,
                  std::uint64_t unix_us, std::int64_t subcode = 0);

/// The name a sensor's pose goes by: Sensor07ToTracker ("Tracker" is the frame the shapes are in).
std::string sensorTransformName(std::size_t index);

}  // namespace flexnav
