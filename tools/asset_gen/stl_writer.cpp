#include "tools/asset_gen/stl_writer.h"

#include <Eigen/Geometry>
#include <cmath>
#include <cstdint>
#include <cstring>

namespace slip::asset_gen {
namespace {

void PutU32(std::string& out, std::uint32_t v) {
  for (int i = 0; i < 4; ++i) out += static_cast<char>((v >> (8 * i)) & 0xffu);
}

void PutF32(std::string& out, double v) {
  const float f = static_cast<float>(v);
  std::uint32_t bits = 0;
  std::memcpy(&bits, &f, sizeof(bits));
  PutU32(out, bits);
}

}  // namespace

std::string WriteBinaryStl(const TriangleMesh& mesh, const std::string& name) {
  // header: text padded with spaces to 80 bytes (must not start with "solid")
  std::string out = "slipsim binary stl: " + name + " (slip_asset_gen)";
  out.resize(80, ' ');
  PutU32(out, static_cast<std::uint32_t>(mesh.triangles.size()));
  for (const Eigen::Vector3i& t : mesh.triangles) {
    const Eigen::Vector3d& a = mesh.vertices[t[0]];
    const Eigen::Vector3d& b = mesh.vertices[t[1]];
    const Eigen::Vector3d& c = mesh.vertices[t[2]];
    Eigen::Vector3d n = (b - a).cross(c - a);
    n = n.norm() > 0.0 ? Eigen::Vector3d(n.normalized()) : Eigen::Vector3d::Zero();
    // normals rounded to 1e-6 so last-bit differences between builds do not change the bytes
    for (int i = 0; i < 3; ++i) PutF32(out, std::round(n[i] * 1e6) / 1e6 + 0.0);
    for (const Eigen::Vector3d* v : {&a, &b, &c}) {
      for (int i = 0; i < 3; ++i) PutF32(out, (*v)[i]);
    }
    out += '\0';
    out += '\0';
  }
  return out;
}

}  // namespace slip::asset_gen
