#include "tools/asset_gen/lathe_mesh.h"

#include <cmath>
#include <stdexcept>

namespace slip::asset_gen {
namespace {

constexpr double kPi = 3.14159265358979323846;

// outward normal of a profile segment in (r, z): the solid lies to the left of travel
Eigen::Vector2d SegmentNormal(const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  const Eigen::Vector2d d = b - a;
  return Eigen::Vector2d(d.y(), -d.x()).normalized();
}

}  // namespace

ShadedMesh MakeLathe(const std::vector<Eigen::Vector2d>& profile, const LatheOptions& options) {
  // check the profile
  const int n = static_cast<int>(profile.size());
  if (n < 3) throw std::invalid_argument("lathe profile needs at least 3 points");
  if (profile.front().x() != 0.0 || profile.back().x() != 0.0) {
    throw std::invalid_argument("lathe profile must start and end on the axis (r = 0)");
  }
  for (int i = 1; i + 1 < n; ++i) {
    if (!(profile[i].x() > 0.0)) {
      throw std::invalid_argument("lathe profile interior point on the axis");
    }
  }
  for (int i = 0; i + 1 < n; ++i) {
    if ((profile[i + 1] - profile[i]).norm() <= 0.0) {
      throw std::invalid_argument("lathe profile has a zero-length segment");
    }
  }
  if (options.segments < 3) throw std::invalid_argument("lathe needs at least 3 segments");

  std::vector<Eigen::Vector2d> pts = profile;
  for (Eigen::Vector2d& p : pts) p.x() *= options.radius_scale;
  std::vector<Eigen::Vector2d> seg_normal(n - 1);
  for (int i = 0; i + 1 < n; ++i) seg_normal[i] = SegmentNormal(pts[i], pts[i + 1]);

  ShadedMesh out;
  const int m = options.segments;
  std::vector<double> cos_t(m), sin_t(m);
  for (int j = 0; j < m; ++j) {
    const double t = options.phase + 2.0 * kPi * j / m;
    cos_t[j] = std::cos(t);
    sin_t[j] = std::sin(t);
  }
  auto add_ring = [&](const Eigen::Vector2d& p, const Eigen::Vector2d& nrm) {
    const int first = static_cast<int>(out.mesh.vertices.size());
    for (int j = 0; j < m; ++j) {
      out.mesh.vertices.emplace_back(p.x() * cos_t[j], p.x() * sin_t[j], p.y());
      out.normals.emplace_back(nrm.x() * cos_t[j], nrm.x() * sin_t[j], nrm.y());
    }
    return first;
  };

  // poles, then per interior point one ring (smooth) or two (crease): ring_in ends segment i-1,
  // ring_out starts segment i
  const int pole_start = 0;
  out.mesh.vertices.emplace_back(0.0, 0.0, pts.front().y());
  out.normals.emplace_back(0.0, 0.0, -1.0);
  const int pole_end = 1;
  out.mesh.vertices.emplace_back(0.0, 0.0, pts.back().y());
  out.normals.emplace_back(0.0, 0.0, 1.0);
  std::vector<int> ring_in(n, -1), ring_out(n, -1);
  const double cos_crease = std::cos(options.crease_angle);
  for (int i = 1; i + 1 < n; ++i) {
    const Eigen::Vector2d& n_in = seg_normal[i - 1];
    const Eigen::Vector2d& n_out = seg_normal[i];
    if (n_in.dot(n_out) < cos_crease) {
      ring_in[i] = add_ring(pts[i], n_in);
      ring_out[i] = add_ring(pts[i], n_out);
    } else {
      ring_in[i] = ring_out[i] = add_ring(pts[i], (n_in + n_out).normalized());
    }
  }

  // bands between consecutive points; fans at the poles
  for (int i = 0; i + 1 < n; ++i) {
    for (int j = 0; j < m; ++j) {
      const int jn = (j + 1) % m;
      if (i == 0) {
        out.mesh.triangles.emplace_back(pole_start, ring_in[1] + jn, ring_in[1] + j);
      } else if (i + 2 == n) {
        out.mesh.triangles.emplace_back(ring_out[i] + j, ring_out[i] + jn, pole_end);
      } else {
        const int a = ring_out[i] + j, b = ring_out[i] + jn;
        const int c = ring_in[i + 1] + jn, d = ring_in[i + 1] + j;
        out.mesh.triangles.emplace_back(a, b, c);
        out.mesh.triangles.emplace_back(a, c, d);
      }
    }
  }
  return out;
}

std::vector<Eigen::Vector2d> RoundCorners(const std::vector<Eigen::Vector2d>& corners,
                                          const std::vector<double>& fillets, int arc_segments) {
  if (fillets.size() != corners.size()) throw std::invalid_argument("one fillet per corner");
  if (arc_segments < 1) throw std::invalid_argument("arc_segments must be >= 1");
  const int n = static_cast<int>(corners.size());

  // tangent length of each fillet along its two segments
  std::vector<double> tangent(n, 0.0), turn(n, 0.0);
  for (int i = 1; i + 1 < n; ++i) {
    if (fillets[i] <= 0.0) continue;
    const Eigen::Vector2d u = (corners[i] - corners[i - 1]).normalized();
    const Eigen::Vector2d v = (corners[i + 1] - corners[i]).normalized();
    const double cross = u.x() * v.y() - u.y() * v.x();
    turn[i] = std::atan2(cross, u.dot(v));
    tangent[i] = fillets[i] * std::tan(0.5 * std::abs(turn[i]));
  }
  for (int i = 0; i + 1 < n; ++i) {
    if (tangent[i] + tangent[i + 1] > (corners[i + 1] - corners[i]).norm() * (1.0 + 1e-12)) {
      throw std::invalid_argument("fillets overlap on a profile segment");
    }
  }

  // walk the corners, emitting each arc from its start tangent point to its end tangent point
  std::vector<Eigen::Vector2d> out;
  out.push_back(corners.front());
  for (int i = 1; i + 1 < n; ++i) {
    if (tangent[i] <= 0.0 || std::abs(turn[i]) < 1e-12) {
      out.push_back(corners[i]);
      continue;
    }
    const Eigen::Vector2d u = (corners[i] - corners[i - 1]).normalized();
    const Eigen::Vector2d a = corners[i] - u * tangent[i];
    const double side = turn[i] > 0.0 ? 1.0 : -1.0;
    const Eigen::Vector2d centre = a + side * fillets[i] * Eigen::Vector2d(-u.y(), u.x());
    const Eigen::Vector2d arm = a - centre;
    for (int k = 0; k <= arc_segments; ++k) {
      const double t = turn[i] * k / arc_segments;
      const double c = std::cos(t), s = std::sin(t);
      out.push_back(centre + Eigen::Vector2d(c * arm.x() - s * arm.y(), s * arm.x() + c * arm.y()));
    }
  }
  out.push_back(corners.back());

  // drop points that coincide with their predecessor (fillets that meet)
  std::vector<Eigen::Vector2d> unique;
  for (const Eigen::Vector2d& p : out) {
    if (unique.empty() || (p - unique.back()).norm() > 1e-12) unique.push_back(p);
  }
  return unique;
}

}  // namespace slip::asset_gen
