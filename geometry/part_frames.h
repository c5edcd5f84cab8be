#pragma once
// Where imported parts sit, and how they move: a leg mesh is modelled once in its leg's own
// frame and placed on every leg that uses it; it bends with the leg's centre line when the
// stage moves.

#include <string>
#include <vector>

#include "fact/mechanism.h"
#include "fact/rod.h"
#include "geometry/mesh.h"

namespace geometry {

/// A leg's own frame: origin at its ground end (`from`), z along the leg towards the stage,
/// x the TCA frame's n1 (fact::chamberFrame), so a chamber at phase 0 lies along +x.
struct LegFrame {
  fact::Vec3 origin;
  fact::Mat3 axes;  ///< columns x, y, z in world coordinates
  double length = 0.0;
};
LegFrame legFrame(const fact::Constraint& leg);

/// `mesh` with every point p taken to rotation * p + offset.
TriangleMesh transformed(const TriangleMesh& mesh, const fact::Mat3& rotation, const fact::Vec3& offset);

/// A leg mesh placed on its leg. `local` is in the leg frame (metres): the leg runs along
/// +z from z = 0, and the mesh's z is stretched so its far end (its largest z) meets the
/// stage end; one file serves legs of any length. `mismatch` says, in words, how the mesh
/// does not fit a leg of radius `legRadius` (empty when it does): not starting at z = 0,
/// off the axis, much wider or narrower than the leg, or stretched by more than 2x either
/// way (a file in the wrong units, or in world coordinates).
/// How `mismatch` states lengths: in the scene's own unit.
struct LengthUnit {
  double metres = 1.0;
  std::string name = "m";
};
struct PlacedLeg {
  TriangleMesh mesh;  ///< in world coordinates, the leg at rest
  double stretch = 1.0;
  std::string mismatch;
};
PlacedLeg placeLegMesh(const TriangleMesh& local, const fact::Constraint& leg, double legRadius, const LengthUnit& unit = {});

/// The centre line of a leg clamped at `a` (along b - a there) whose far end moved by
/// `tipDisplacement` and turned by the small rotation `tipRotation`: the cubic Hermite beam
/// shape functions that match both (small motions), as frames along the rest length.
std::vector<fact::RodNode> beamCentreLine(const fact::Vec3& a, const fact::Vec3& b, const fact::Vec3& tipDisplacement, const fact::Vec3& tipRotation,
                                          int stations = 24);

/// `rest` (a leg's mesh at rest, world coordinates) carried along a bent centre line: a
/// vertex at axial coordinate s (clamped to the rest length) keeps its offset from the rest
/// centre line, turned by the frame at s relative to the frame at the base. `centreLine`
/// runs from the ground end (s = 0) to the stage end, with rest arc length `s`.
TriangleMesh bentAlong(const TriangleMesh& rest, const fact::Constraint& leg, const std::vector<fact::RodNode>& centreLine);

}  // namespace geometry
