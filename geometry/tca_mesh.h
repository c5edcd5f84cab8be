#pragma once
// The solid of a trichamber actuator: a cylinder with three axial chambers (Fig. 1, 8),
// built with CGAL so that a cut-away view shows the chambers.

#include "fact/mechanism.h"
#include "geometry/mesh.h"

namespace geometry {

/// Chamber layout in the TCA's cross-section (Fig. 10 shows the orientations).
struct ChamberLayout {
  double diameter = 0.0;      ///< chamber diameter (m)
  double radialOffset = 0.0;  ///< chamber centres' distance from the TCA axis (m)
  double phase = 0.0;         ///< angle of chamber 1 from the TCA frame's n1 (rad); the others follow at 120 deg
  double endPlug = 0.05;      ///< fraction of the length sealed at each end (the chambers stop short)

  /// A layout proportioned like the paper's TCAs: chambers a quarter of the outer
  /// diameter wide, centred a quarter of it from the axis.
  static ChamberLayout proportional(double outerDiameter);
};

/// The TCA between `groundEnd` and `stageEnd` with outer diameter `outerDiameter` and three
/// internal chambers. With `cutaway`, the quarter of the solid that faces `viewer` (a
/// point, e.g. the camera) is removed along its length so the chambers show. Throws
/// std::runtime_error if the layout does not fit inside.
TriangleMesh tcaMesh(const fact::Vec3& groundEnd, const fact::Vec3& stageEnd, double outerDiameter, const ChamberLayout& chambers,
                     bool cutaway, const fact::Vec3& viewer = fact::Vec3(1e3, 0, 0), int segments = 40);

/// `leg` (a solid along groundEnd -> stageEnd, e.g. an imported TCA) with the quarter that
/// faces `viewer` cut away along its length, as tcaMesh's cut-away: by CGAL's boolean
/// difference when `leg` is a closed solid, so the cut faces are closed; otherwise, the
/// triangles inside that quarter are dropped and what is behind them shows.
TriangleMesh cutAway(const TriangleMesh& leg, const fact::Vec3& groundEnd, const fact::Vec3& stageEnd, const fact::Vec3& viewer);

/// The volume enclosed by a closed, outward-oriented mesh (divergence theorem).
double enclosedVolume(const TriangleMesh& m);

}  // namespace geometry
