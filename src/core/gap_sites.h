// Where the cloud may have gaps wide enough to be holes, found once for the cloud: what lets
// the cycles stage pass over the classes of a random cloud's sampling gaps without growing
// their patches.
#ifndef HOLES3D_SRC_CORE_GAP_SITES_H
#define HOLES3D_SRC_CORE_GAP_SITES_H

#include <holes3d/core/normals.h>
#include <holes3d/core/rips_complex_2.h>
#include <holes3d/core/types.h>
#include <holes3d/internal/surface_patch.h>

#include <algorithm>
#include <array>
#include <cstddef>
#include <vector>

namespace holes3d::internal {

/// A point p and the centre of a disc of radius radius[p] in p's tangent plane that touches p
/// and holds none of its projected neighbours, one per arc of such directions (p itself when
/// no neighbour comes within the disc's diameter). A gap at least that wide in a nearby
/// projection has the sites of its widest circle among these points, with a centre inside the
/// gap: the test sees fewer points than the gap's patch (the neighbours up to two complex
/// edges away), so it errs towards sites.
struct Gap_site
{
  Point_id point;
  std::array<double, 3> centre;
  /// The point's coordinates: the screen of every class tests them, and a copy beside the
  /// centre saves a cache miss per test.
  std::array<double, 3> position;
};

class Gap_sites
{
public:
  Gap_sites(const Point_coordinates& points, const Rips_complex_2& complex,
            const Normal_vectors& normals, const std::vector<double>& radius, Execution execution);

  std::size_t size() const { return sites_.size(); }
  const Gap_site& operator[](std::size_t s) const { return sites_[s]; }

  /// Calls f(s) for every site s whose centre lies in the axis-aligned box [low, high].
  template <class F>
  void for_each_in_box(const std::array<double, 3>& low, const std::array<double, 3>& high,
                       F f) const
  {
    auto it = std::lower_bound(sites_.begin(), sites_.end(), low[0],
                               [](const Gap_site& s, double x) { return s.centre[0] < x; });
    for (; it != sites_.end() && it->centre[0] <= high[0]; ++it)
      if (it->centre[1] >= low[1] && it->centre[1] <= high[1] && it->centre[2] >= low[2] &&
          it->centre[2] <= high[2])
        f(static_cast<std::size_t>(it - sites_.begin()));
  }

private:
  /// By centre x, then point and centre.
  std::vector<Gap_site> sites_;
};

/// The mean of min_hole_radius over a gap's rim: the floor below which the cycles stage drops
/// the gap as one of the sampling.
double rim_floor(const Gap& gap, const std::vector<double>& min_hole_radius);

/// Whether no class can keep a gap at `site`: in the site's tangent plane, among the points
/// within R = `reach_epsilons` x epsilon of its centre, every gap its point borders ends within
/// R - 0.6 epsilon and is narrower than `margin` x the mean min_hole_radius over its rim. A
/// plane tilted from the tangent one shows such a gap narrower still.
bool borders_only_narrow_gaps(const Point_coordinates& points, const Rips_complex_2& complex,
                              const Normal_vectors& normals,
                              const std::vector<double>& min_hole_radius, double margin,
                              const Gap_site& site, Point_marks& marks, double reach_epsilons = 3);

} // namespace holes3d::internal

#endif // HOLES3D_SRC_CORE_GAP_SITES_H
