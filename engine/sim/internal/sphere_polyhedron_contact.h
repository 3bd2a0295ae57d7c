#pragma once
// Internal to slip_sim: the exact contact of a sphere (the gripper's domed pads) with a convex polyhedral
// shape (the objects' hulls), in place of GJK's iterative one.
//
// A sphere's core is its centre, so the distance between the two margin-inflated shapes is
// |c - x| - margin - radius, x the point of the polyhedron's core nearest to the centre c
// (NearestPointOnConvexPolyhedron: a face projection or an edge point, exact up to rounding). GJK finds
// the same point only to its relative tolerance (1e-6 of the squared distance) and spends most of a pad
// contact's narrowphase on it. The point is reported as Bullet's GJK reports it: normal on body 1 pointing
// from body 1 to body 0, the point on body 1's surface, the signed distance.

#include <BulletCollision/CollisionDispatch/btCollisionObjectWrapper.h>
#include <BulletCollision/CollisionShapes/btConvexPolyhedron.h>
#include <BulletCollision/NarrowPhaseCollision/btDiscreteCollisionDetectorInterface.h>

#include <memory>

#include "engine/core/convex_polyhedron.h"

namespace slip::internal {

/// A shape's core (the solid its margin inflates) as a ConvexPolyhedron: a box's implicit half extents, a
/// hull's polyhedral features (built from its core points); null for any other shape.
std::unique_ptr<ConvexPolyhedron> CorePolyhedronOf(const btCollisionShape& shape);

/// The ConvexPolyhedron a shape carries (set by the body builder in its user pointer), or null.
const ConvexPolyhedron* PolyhedronOf(const btCollisionShape& shape);

/// A sphere and a shape that carries its polyhedron, in either order.
bool IsSpherePolyhedronPair(const btCollisionShape& shape0, const btCollisionShape& shape1);

/// Reports the pair's closest points to `out` when their distance is below `max_distance` plus both
/// margins (GJK's reporting rule). Returns false, reporting nothing, when the sphere's centre is inside
/// the polyhedron's core, where a penetration solver is needed.
bool SpherePolyhedronContact(const btCollisionObjectWrapper* body0, const btCollisionObjectWrapper* body1,
                             double max_distance, btDiscreteCollisionDetectorInterface::Result& out);

}  // namespace slip::internal
