// A reference mesh as a scene with ground truth: the cloud is its vertices or uniform samples of
// its faces, and each border cycle of the mesh is one hole (or the outer border of an open
// surface).
#ifndef HOLES3D_TOOLS_REFERENCE_MESH_H
#define HOLES3D_TOOLS_REFERENCE_MESH_H

#include <holes3d/core/types.h>
#include <holes3d/tools/evaluation.h>

#include <cstddef>
#include <string>
#include <vector>

namespace holes3d::tools {

struct Reference_scene
{
  Point_coordinates points;
  /// One hole per border cycle, ids 0, 1, ... in the order CGAL's extract_boundary_cycles gives.
  Ground_truth ground_truth;
  std::vector<std::string> warnings;
};

/// Reads a triangle mesh (OFF, PLY or OBJ) with CGAL. The cloud is its vertices (samples 0) or
/// `samples` points drawn uniformly on its faces (fixed seed: the same cloud every run). A
/// border cycle's rim is its vertices, or the samples within 1.5 median spacings of its edges
/// (the holebench rim band). Its type: outer when the mesh lies inside it (more than half of
/// the cells inside the cycle, projected on its least-squares plane, hold a vertex reached from
/// the cycle through mesh edges that stay inside, and half an edge inside), else classify_hole's
/// type with the mesh's vertex normals (physical iff an orthogonal chain holds 25 %, else surface).
/// \throws holes3d::Input_error if the file cannot be read, is empty or not a triangle mesh.
Reference_scene read_reference_scene(const std::string& path, std::size_t samples);

} // namespace holes3d::tools

#endif // HOLES3D_TOOLS_REFERENCE_MESH_H
