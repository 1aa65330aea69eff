// Pieces of analytic surface for the scene generator: each maps the unit square onto itself
// preserving area (so uniform draws and jittered grids on the square are uniform on the
// surface), and the pieces a sensor looks at also intersect rays.
#ifndef HOLES3D_TOOLS_SCENE_PATCHES_H
#define HOLES3D_TOOLS_SCENE_PATCHES_H

#include "scene_geometry.h"

#include <array>
#include <cstddef>
#include <functional>
#include <optional>
#include <vector>

namespace holes3d::tools::scenes {

struct Sample
{
  Vector_3 position;
  Vector_3 normal;
  /// The position of the patch it lies on.
  std::size_t patch = 0;
};

struct Ray
{
  Vector_3 origin;
  /// Unit length.
  Vector_3 direction;
};

struct Ray_hit
{
  double t = 0;
  Sample sample;
};

/// Whether a surface sample is there to stop a ray (scenes cut openings out of patches).
using Surface_test = std::function<bool(const Sample&)>;

struct Patch
{
  double area = 0;
  /// Length of the square's b side over its a side, as lengths on the surface: the jittered
  /// grid makes cells of this shape, roughly square on the surface.
  double aspect = 1;
  /// Area-preserving map of [0, 1)^2 onto the patch (empty for the blob).
  std::function<Sample(double a, double b)> map;
  /// A uniform random sample: map of two uniforms in turn (the torus keeps its older rejection
  /// draw, so that its scenes keep their bytes; the blob, without a map, draws by rejection).
  std::function<Sample(Random&)> draw;
  /// Grid sampling: pieces whose maps have no singular point, in place of `map` where it has
  /// one (the poles of a sphere, the centre of a disc: cells there would be slivers); empty:
  /// `map` itself.
  std::vector<Patch> grid_pieces;
  /// The ray's first point on the patch after t_min where `exists` holds (called with the
  /// sample's patch set to `index`); empty function for patches no sensor looks at.
  std::function<std::optional<Ray_hit>(const Ray& ray, double t_min, std::size_t index,
                                       const Surface_test& exists)>
      intersect;
};

/// The rectangle [x0, x1] x [y0, y1] of the plane z = `z`, facing `up` (+1) or down (-1).
Patch rectangle_patch(double x0, double x1, double y0, double y1, double z, double up);

/// A side of the box [x0, x1] x [y0, y1] x [z0, z1]: `axis` 0 or 1, at its low or high end.
Patch box_side_patch(const std::array<double, 6>& box, int axis, bool high);

/// The side of a cylinder (one layer, normals outwards or `inwards`).
Patch cylinder_patch(const Vector_3& center, const Vector_3& axis, double radius, double length,
                     bool inwards);

/// The disc of `radius` about the origin in the plane z = 0, facing down.
Patch disc_patch(double radius);

/// The annulus inner <= r <= outer about `pose`'s origin in its xy plane, facing its z axis.
Patch annulus_patch(const Pose& pose, double inner, double outer);

/// The unit sphere about the origin.
Patch sphere_patch();

/// A torus around `axis` through `center`: tube centre line radius `major`, tube radius
/// `minor`.
Patch torus_patch(const Vector_3& center, const Vector_3& axis, double major, double minor);

/// Signed distance to that torus (negative inside the tube).
double torus_distance(const Vector_3& p, const Vector_3& center, const Vector_3& axis, double major,
                      double minor);

/// A tube of `radius` about a centre line of `length` with constant `curvature` (0: straight):
/// in `pose`'s frame the line starts at the origin along x and bends towards y.
Patch tube_patch(const Pose& pose, double curvature, double length, double radius);

/// The centre line of that tube at arc length s, and its unit tangent, in the tube's frame.
Vector_3 tube_center_line(double curvature, double s);
Vector_3 tube_tangent(double curvature, double s);

/// The spheroid x^2 / e^2 + y^2 / e^2 + z^2 / p^2 = 1 (e `equatorial`, p `polar` semi-axis)
/// in `pose`'s frame.
Patch spheroid_patch(const Pose& pose, double equatorial, double polar);

/// A closed, non-convex blob in `pose`'s frame: the star-shaped surface at distance
/// blob_radius(u) from the origin in each direction u, a peanut (waist 0.6, ends 1.4) with
/// bumps. Uniform draws by rejection; no area-preserving map (no grid sampling).
Patch blob_patch(const Pose& pose);
double blob_radius(const Vector_3& direction);

} // namespace holes3d::tools::scenes

#endif // HOLES3D_TOOLS_SCENE_PATCHES_H
