// A lower bound on the length of a closed walk that winds around a point, from the segments the
// walk is made of: what lets the minimal-cycle search skip most sources and vertices around an
// elongated hole, where a disc about the hole's centre bounds the walks poorly.
#ifndef HOLES3D_SRC_CORE_ENCLOSURE_BOUND_H
#define HOLES3D_SRC_CORE_ENCLOSURE_BOUND_H

#include <holes3d/internal/plane_projection.h>

#include <cstddef>
#include <cstdint>
#include <vector>

namespace holes3d::internal {

/// The face of the segments' arrangement that holds the centre c is empty of every segment, so
/// a closed walk along segments that winds around c (an odd number of ray crossings) winds
/// around all of it, and is at least as long as the perimeter of any set K inside the face,
/// and at least perimeter(conv(K + x)) when it passes through x. K is star-shaped about c: per
/// angular sector, the sector of c up to the nearest segment that reaches into it (a segment's
/// distance to c, over the whole segment: conservative).
class Enclosure_bound
{
public:
  /// The segments are {positions[a], positions[targets[k]]} for k in [offsets[a],
  /// offsets[a + 1]) with both ends `usable`: the walks bounded are those along usable
  /// segments (a walk shorter than the bound sought uses no vertex known to lie on longer
  /// walks only, and the fewer the segments, the larger K). No sector reaches beyond `cap` (a
  /// walk shorter than 2 cap cannot enclose a point that far from c). If a segment passes
  /// through c, K is c alone.
  Enclosure_bound(const std::vector<Point_2>& positions, const std::vector<std::size_t>& offsets,
                  const std::vector<std::uint32_t>& targets, const std::vector<char>& usable,
                  const Point_2& centre, double cap);

  /// A lower bound on the length of a closed walk along the segments that winds around c and
  /// passes through x: perimeter(conv(K + x)), rounded down.
  double through(const Point_2& x) const;

private:
  std::vector<Point_2> hull_;  // conv(K), counter-clockwise, without repeats
  std::vector<double> prefix_; // prefix_[i]: length of hull edges 0 .. i-1
};

} // namespace holes3d::internal

#endif // HOLES3D_SRC_CORE_ENCLOSURE_BOUND_H
