// The path between two vertices of a rooted tree given by parent and depth arrays, found by
// climbing to their lowest common ancestor in time linear in its length.
#ifndef HOLES3D_SRC_CORE_TREE_PATH_H
#define HOLES3D_SRC_CORE_TREE_PATH_H

#include <holes3d/core/types.h>

#include <vector>

namespace holes3d::internal {

/// The vertices from u to v, both included. \pre u and v are in one tree.
template <class Parents, class Depths>
std::vector<Point_id> tree_path(const Parents& parent, const Depths& depth, Point_id u, Point_id v)
{
  std::vector<Point_id> from_u, from_v;
  while (depth[u] > depth[v]) {
    from_u.push_back(u);
    u = parent[u];
  }
  while (depth[v] > depth[u]) {
    from_v.push_back(v);
    v = parent[v];
  }
  while (u != v) {
    from_u.push_back(u);
    u = parent[u];
    from_v.push_back(v);
    v = parent[v];
  }
  from_u.push_back(u);
  from_u.insert(from_u.end(), from_v.rbegin(), from_v.rend());
  return from_u;
}

} // namespace holes3d::internal

#endif // HOLES3D_SRC_CORE_TREE_PATH_H
