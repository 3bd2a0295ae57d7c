#include "engine/sim/internal/sphere_polyhedron_contact.h"

#include <BulletCollision/CollisionShapes/btBoxShape.h>
#include <BulletCollision/CollisionShapes/btConvexHullShape.h>
#include <BulletCollision/CollisionShapes/btSphereShape.h>

#include <cmath>
#include <vector>

#include "engine/sim/internal/bullet_bodies.h"

namespace slip::internal {

namespace {

ConvexPolyhedron ConvexPolyhedronOf(const btConvexPolyhedron& polyhedron) {
  std::vector<Eigen::Vector3d> vertices;
  vertices.reserve(static_cast<size_t>(polyhedron.m_vertices.size()));
  for (int i = 0; i < polyhedron.m_vertices.size(); ++i) vertices.push_back(FromBt(polyhedron.m_vertices[i]));
  std::vector<std::vector<int>> faces;
  std::vector<Eigen::Vector4d> planes;
  for (int f = 0; f < polyhedron.m_faces.size(); ++f) {
    const btFace& face = polyhedron.m_faces[f];
    faces.emplace_back(face.m_indices.size() > 0 ? &face.m_indices[0] : nullptr,
                       face.m_indices.size() > 0 ? &face.m_indices[0] + face.m_indices.size() : nullptr);
    planes.emplace_back(face.m_plane[0], face.m_plane[1], face.m_plane[2], face.m_plane[3]);
  }
  return MakeConvexPolyhedron(std::move(vertices), faces, planes);
}

}  // namespace

std::unique_ptr<ConvexPolyhedron> CorePolyhedronOf(const btCollisionShape& shape) {
  // a box's polyhedral features span its full extents, its core is the implicit box
  if (shape.getShapeType() == BOX_SHAPE_PROXYTYPE)
    return std::make_unique<ConvexPolyhedron>(
        MakeBoxPolyhedron(FromBt(static_cast<const btBoxShape&>(shape).getImplicitShapeDimensions())));
  if (shape.getShapeType() == CONVEX_HULL_SHAPE_PROXYTYPE) {
    const auto& hull = static_cast<const btConvexHullShape&>(shape);
    if (hull.getConvexPolyhedron() != nullptr) return std::make_unique<ConvexPolyhedron>(ConvexPolyhedronOf(*hull.getConvexPolyhedron()));
  }
  return nullptr;
}

const ConvexPolyhedron* PolyhedronOf(const btCollisionShape& shape) {
  return shape.isPolyhedral() ? static_cast<const ConvexPolyhedron*>(shape.getUserPointer()) : nullptr;
}

bool IsSpherePolyhedronPair(const btCollisionShape& shape0, const btCollisionShape& shape1) {
  const bool sphere0 = shape0.getShapeType() == SPHERE_SHAPE_PROXYTYPE;
  const bool sphere1 = shape1.getShapeType() == SPHERE_SHAPE_PROXYTYPE;
  return (sphere0 && PolyhedronOf(shape1) != nullptr) || (sphere1 && PolyhedronOf(shape0) != nullptr);
}

bool SpherePolyhedronContact(const btCollisionObjectWrapper* body0, const btCollisionObjectWrapper* body1,
                             double max_distance, btDiscreteCollisionDetectorInterface::Result& out) {
  const bool sphere_first = body0->getCollisionShape()->getShapeType() == SPHERE_SHAPE_PROXYTYPE;
  const btCollisionObjectWrapper* sphere = sphere_first ? body0 : body1;
  const btCollisionObjectWrapper* hull = sphere_first ? body1 : body0;
  const double radius = static_cast<const btSphereShape*>(sphere->getCollisionShape())->getRadius();  // [m]
  const double margin = hull->getCollisionShape()->getMargin();                                       // [m]
  const btTransform& X_WH = hull->getWorldTransform();
  const btVector3 c_W = sphere->getWorldTransform().getOrigin();
  Eigen::Vector3d x_H;
  if (!NearestPointOnConvexPolyhedron(*PolyhedronOf(*hull->getCollisionShape()), FromBt(X_WH.invXform(c_W)), &x_H))
    return false;
  const btVector3 x_W = X_WH * ToBt(x_H);
  const btVector3 centre_to_hull = x_W - c_W;
  const double length = centre_to_hull.length();  // [m] between the cores
  if (!(length > 0.0)) return false;
  const double distance = length - margin - radius;
  const double reach = max_distance + margin + radius;
  if (distance >= 0.0 && distance * distance >= reach * reach) return true;
  // Bullet's convention: the normal on body 1 points from body 1 towards body 0
  const btVector3 normal = (sphere_first ? -centre_to_hull : centre_to_hull) / length;
  const btVector3 on_body1 = sphere_first ? x_W + normal * margin : c_W + normal * radius;
  out.addContactPoint(normal, on_body1, distance);
  return true;
}

}  // namespace slip::internal
