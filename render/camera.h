#pragma once
// Pinhole and orthographic cameras.

#include <optional>
#include <vector>

#include "fact/types.h"

namespace render {

struct Ray {
  fact::Vec3 origin, direction;  ///< direction is unit length
};

struct Camera {
  fact::Vec3 eye{0, -1, 0};
  fact::Vec3 target{0, 0, 0};
  fact::Vec3 up{0, 0, 1};
  double fovDegrees = 30.0;  ///< vertical field of view (perspective)
  double orthoHeight = 0.0;  ///< > 0: orthographic, with this height of view (scene length)

  bool orthographic() const { return orthoHeight > 0.0; }
  /// The ray through image position (x, y) in pixels (continuous; (0,0) is the top-left
  /// corner of the top-left pixel) of a width x height image.
  Ray rayThrough(double x, double y, int width, int height) const;
  /// Where a point lands in the image, in pixels (for labels and projection checks).
  fact::Vec3 project(const fact::Vec3& p, int width, int height) const;
};

/// A camera's rays for one image size, with what every ray shares (the camera's basis, the
/// field of view's tangent, the aspect ratio) computed once: the same rays as
/// Camera::rayThrough, bit for bit.
class RayGenerator {
 public:
  RayGenerator(const Camera& camera, int width, int height);
  Ray through(double x, double y) const;

  /// The same rays as affine functions of the pixel position, for a tracer that builds
  /// them in single precision: the ray through (x, y) leaves origin0 + x originX + y originY
  /// along direction0 + x directionX + y directionY (normalised).
  struct Affine {
    fact::Vec3 origin0, originX, originY, direction0, directionX, directionY;
  };
  Affine affine() const;

 private:
  fact::Vec3 eye_, forward_, right_, up_;
  double width_, height_, aspect_, halfHeight_, tanHalf_;
  bool orthographic_;
};

/// A part of an image, in fractions of its width and height from the top-left corner.
struct ImageRegion {
  double x0 = 0, y0 = 0, x1 = 1, y1 = 1;
};

/// `rough` moved along and across its line of sight (direction, up and field of view
/// kept) so that every point lands inside `region` of a width x height image with `margin`
/// (a fraction of the image's size) free on each side, as large as it can be. An
/// orthographic camera keeps its direction and gets the view height that fits. With
/// `centre`, the camera keeps looking at it (a turntable orbits about it), only its distance
/// is chosen, and the region is the whole image.
Camera fitCamera(const Camera& rough, const std::vector<fact::Vec3>& points, int width, int height, double margin, const ImageRegion& region = {},
                 const std::optional<fact::Vec3>& centre = std::nullopt);

}  // namespace render
