#include "io/files/binary_stl.h"

#include <cmath>
#include <cstdint>
#include <cstring>
#include <stdexcept>

namespace flexnav {

namespace {

constexpr std::size_t kHeaderBytes = 84, kTriangleBytes = 50;
constexpr std::uint32_t kEmpty = 0xFFFFFFFFu;

std::uint32_t countOf(const std::string& bytes) {
  std::uint32_t count = 0;
  std::memcpy(&count, bytes.data() + 80, 4);
  return count;
}

std::uint32_t bitsOf(float value) {
  value += 0.0f;  // -0 becomes +0: the same corner
  std::uint32_t bits = 0;
  std::memcpy(&bits, &value, 4);
  return bits;
}

// Open addressing over the unique corners found so far, by their bit patterns.
class CornerTable {
 public:
  explicit CornerTable(std::size_t corners) {
    std::size_t size = 1;
    while (size < 2 * corners) size <<= 1;  // at most half full even if no corner is shared
    slots_.assign(size, kEmpty);
    mask_ = size - 1;
  }
  // The points hold the keys' floats bit for bit (-0 already made +0), so they are compared directly.
  unsigned indexOf(const std::uint32_t key[3], std::vector<Eigen::Vector3f>& points) {
    std::size_t slot = (key[0] * 0x9E3779B1u ^ key[1] * 0x85EBCA77u ^ key[2] * 0xC2B2AE3Du) & mask_;
    for (;; slot = (slot + 1) & mask_) {
      const std::uint32_t index = slots_[slot];
      if (index == kEmpty) break;
      if (std::memcmp(points[index].data(), key, 12) == 0) return index;
    }
    slots_[slot] = static_cast<std::uint32_t>(points.size());
    float v[3];
    std::memcpy(v, key, 12);
    points.emplace_back(v[0], v[1], v[2]);
    return slots_[slot];
  }

 private:
  std::vector<std::uint32_t> slots_;
  std::size_t mask_ = 0;
};

}  // namespace

bool isBinaryStl(const std::string& bytes) {
  return bytes.size() >= kHeaderBytes && bytes.size() == kHeaderBytes + kTriangleBytes * static_cast<std::size_t>(countOf(bytes));
}

TriangleMesh parseBinaryStl(const std::string& bytes, const std::string& source) {
  const std::uint32_t count = countOf(bytes);
  if (count == 0) throw std::runtime_error(source + ": mesh has no triangles");
  TriangleMesh mesh;
  mesh.parts = 1;
  mesh.triangles.reserve(count);
  mesh.points.reserve(count / 2 + 3);  // a closed surface has about half as many corners as triangles
  CornerTable table(3 * static_cast<std::size_t>(count));
  for (std::uint32_t t = 0; t < count; ++t) {
    const char* corner = bytes.data() + kHeaderBytes + kTriangleBytes * t + 12;  // past the normal
    std::array<unsigned, 3> triangle{};
    for (int k = 0; k < 3; ++k, corner += 12) {
      float v[3];
      std::memcpy(v, corner, 12);
      if (!std::isfinite(v[0]) || !std::isfinite(v[1]) || !std::isfinite(v[2]))
        throw std::runtime_error(source + ": triangle " + std::to_string(t + 1) + " has a corner that is not a finite point");
      const std::uint32_t key[3] = {bitsOf(v[0]), bitsOf(v[1]), bitsOf(v[2])};
      triangle[k] = table.indexOf(key, mesh.points);
    }
    mesh.triangles.push_back(triangle);
  }
  return mesh;
}

}  // namespace flexnav
