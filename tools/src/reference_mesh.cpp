#include <holes3d/tools/reference_mesh.h>

#include <holes3d/core/hole_classification.h>
#include <holes3d/core/spacing.h>
#include <holes3d/internal/plane_projection.h>
#include <holes3d/internal/surface_patch.h>
#include <holes3d/io/read_point_cloud.h>

#include <CGAL/AABB_segment_primitive.h>
#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/Polygon_mesh_processing/border.h>
#include <CGAL/Polygon_mesh_processing/compute_normal.h>
#include <CGAL/Polygon_mesh_processing/distance.h>
#include <CGAL/Polygon_mesh_processing/repair.h>
#include <CGAL/Random.h>
#include <CGAL/Simple_cartesian.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <iterator>
#include <limits>

namespace holes3d::tools {

namespace {

using Kernel = CGAL::Simple_cartesian<double>;
using Point_3 = Kernel::Point_3;
using Vector_3 = Kernel::Vector_3;
using Segment_3 = Kernel::Segment_3;
using Mesh = CGAL::Surface_mesh<Point_3>;
using Vertex = Mesh::Vertex_index;
using Halfedge = Mesh::Halfedge_index;
namespace PMP = CGAL::Polygon_mesh_processing;

/// The seed of the face sampling: the same cloud on every run.
constexpr unsigned int sampling_seed = 1;
/// Rim points of a sampled cloud: within this many median spacings of a border edge (the
/// holebench rim band).
constexpr double rim_band = 1.5;
/// At most this many occupancy cells per cycle (larger cells beyond).
constexpr double max_cells = 250000;

Mesh read_mesh(const std::string& path, std::vector<std::string>& warnings)
{
  std::error_code error;
  if (!std::filesystem::is_regular_file(path, error))
    throw Input_error(path,
                      std::filesystem::exists(path, error) ? "not a regular file" : "no such file");
  Mesh mesh;
  if (!CGAL::IO::read_polygon_mesh(path, mesh))
    throw Input_error(path, "cannot be read as a polygon mesh (OFF, PLY or OBJ whose faces form "
                            "a manifold surface)");
  if (mesh.number_of_faces() == 0)
    throw Input_error(path, "the mesh has no faces");
  if (!CGAL::is_triangle_mesh(mesh))
    throw Input_error(path, "not a triangle mesh (every face must be a triangle)");
  // Vertices of no face are no part of the surface (and have no normal).
  const std::size_t isolated = PMP::remove_isolated_vertices(mesh);
  if (isolated > 0) {
    mesh.collect_garbage();
    warnings.push_back(std::to_string(isolated) + " vertices of no face ignored");
  }
  return mesh;
}

std::vector<std::vector<Point_id>> border_cycles(const Mesh& mesh)
{
  std::vector<Halfedge> starts;
  PMP::extract_boundary_cycles(mesh, std::back_inserter(starts));
  std::vector<std::vector<Point_id>> cycles;
  for (Halfedge start : starts) {
    std::vector<Point_id> cycle;
    for (Halfedge h : CGAL::halfedges_around_face(start, mesh))
      cycle.push_back(static_cast<Point_id>(std::size_t(mesh.target(h))));
    cycles.push_back(std::move(cycle));
  }
  return cycles;
}

double median_edge_length(const Mesh& mesh)
{
  std::vector<double> lengths;
  for (Mesh::Edge_index e : mesh.edges())
    lengths.push_back(std::sqrt(
        CGAL::squared_distance(mesh.point(mesh.vertex(e, 0)), mesh.point(mesh.vertex(e, 1)))));
  std::nth_element(lengths.begin(), lengths.begin() + std::ptrdiff_t(lengths.size() / 2),
                   lengths.end());
  return lengths[lengths.size() / 2];
}

/// Distance from `q` to the polygon's edges.
double distance_to_edges(const internal::Polygon_2& polygon, const internal::Point_2& q)
{
  const std::vector<internal::Point_2>& vertices = polygon.vertices();
  double nearest = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < vertices.size(); ++i) {
    const internal::Kernel::Segment_2 edge(vertices[i], vertices[(i + 1) % vertices.size()]);
    nearest = std::min(nearest, std::sqrt(CGAL::squared_distance(edge, q)));
  }
  return nearest;
}

/// The mesh lies inside the cycle: the vertices reached from it through edges that stay inside
/// its projection, and that project at least `margin` inside, cover more than half of it. The
/// margin keeps a tube's own vertices, which project onto its end's circle, from filling it.
bool is_outer(const Mesh& mesh, const Point_coordinates& vertices,
              const std::vector<Point_id>& cycle, double cell, double margin)
{
  const internal::Plane_frame frame = internal::fit_plane(vertices, cycle);
  std::vector<internal::Point_2> projected;
  for (Point_id id : cycle)
    projected.push_back(frame.project(vertices[id]));
  const internal::Polygon_2 polygon(std::move(projected));
  const auto neighbors_of = [&mesh](Point_id p) {
    std::vector<Point_id> neighbors;
    for (Vertex w : CGAL::vertices_around_target(mesh.halfedge(Vertex(p)), mesh))
      neighbors.push_back(static_cast<Point_id>(std::size_t(w)));
    return neighbors;
  };
  internal::Point_marks marks(vertices.size());
  const internal::Projected_points patch =
      internal::grow_patch(vertices, cycle, frame, polygon, neighbors_of, marks);
  std::vector<internal::Point_2> interior;
  for (std::size_t i = cycle.size(); i < patch.positions.size(); ++i)
    if (distance_to_edges(polygon, patch.positions[i]) >= margin)
      interior.push_back(patch.positions[i]);
  return internal::occupancy(polygon, interior, cell, max_cells) > 0.5;
}

Loop_type border_type(const Mesh& mesh, const Point_coordinates& vertices,
                      const Normal_vectors& normals, const std::vector<Point_id>& cycle,
                      double edge_length)
{
  if (is_outer(mesh, vertices, cycle, 2 * edge_length, edge_length / 2))
    return Loop_type::outer;
  return classify_hole(vertices, normals, cycle).type;
}

/// Per sample, the border cycle whose edges are nearest within `band`, if any.
std::vector<std::vector<Point_id>> sampled_rims(const Mesh& mesh,
                                                const std::vector<std::vector<Point_id>>& cycles,
                                                const Point_coordinates& samples, double band)
{
  using Primitive = CGAL::AABB_segment_primitive<Kernel, std::vector<Segment_3>::const_iterator>;
  using Tree = CGAL::AABB_tree<CGAL::AABB_traits<Kernel, Primitive>>;
  std::vector<Segment_3> segments;
  std::vector<std::size_t> cycle_of_segment;
  for (std::size_t c = 0; c < cycles.size(); ++c)
    for (std::size_t i = 0; i < cycles[c].size(); ++i) {
      segments.emplace_back(mesh.point(Vertex(cycles[c][i])),
                            mesh.point(Vertex(cycles[c][(i + 1) % cycles[c].size()])));
      cycle_of_segment.push_back(c);
    }
  std::vector<std::vector<Point_id>> rims(cycles.size());
  if (segments.empty())
    return rims;
  Tree tree(segments.cbegin(), segments.cend());
  tree.accelerate_distance_queries();
  for (std::size_t s = 0; s < samples.size(); ++s) {
    const Point_3 p(samples[s][0], samples[s][1], samples[s][2]);
    const auto [closest, primitive] = tree.closest_point_and_primitive(p);
    if (CGAL::squared_distance(p, closest) <= band * band)
      rims[cycle_of_segment[std::size_t(primitive - segments.cbegin())]].push_back(
          static_cast<Point_id>(s));
  }
  return rims;
}

} // namespace

Reference_scene read_reference_scene(const std::string& path, std::size_t samples)
{
  Reference_scene scene;
  Mesh mesh = read_mesh(path, scene.warnings);
  Point_coordinates vertices;
  for (Vertex v : mesh.vertices()) {
    const Point_3& p = mesh.point(v);
    vertices.push_back({p.x(), p.y(), p.z()});
  }
  auto normal_map = mesh.add_property_map<Vertex, Vector_3>("v:evaluation_normal").first;
  PMP::compute_vertex_normals(mesh, normal_map);
  Normal_vectors normals;
  for (Vertex v : mesh.vertices()) {
    const Vector_3& n = normal_map[v];
    normals.push_back({n.x(), n.y(), n.z()});
  }

  scene.ground_truth.name = std::filesystem::path(path).stem().string();
  const std::vector<std::vector<Point_id>> cycles = border_cycles(mesh);
  std::vector<std::vector<Point_id>> rims = cycles;
  if (samples == 0) {
    scene.points = vertices;
  } else {
    std::vector<Point_3> drawn;
    // CGAL 5.5 seeds only the choice of the face: the point inside it comes from the default
    // generator, which is seeded from the clock. Seeding both makes the cloud reproducible.
    CGAL::get_default_random() = CGAL::Random(sampling_seed);
    PMP::sample_triangle_mesh(mesh, std::back_inserter(drawn),
                              CGAL::parameters::use_random_uniform_sampling(true)
                                  .number_of_points_on_faces(samples)
                                  .do_sample_vertices(false)
                                  .do_sample_edges(false)
                                  .random_seed(sampling_seed));
    for (const Point_3& p : drawn)
      scene.points.push_back({p.x(), p.y(), p.z()});
    if (scene.points.size() < 3)
      throw Input_error(path, "the sampling gave fewer than 3 points");
    rims = sampled_rims(mesh, cycles, scene.points,
                        rim_band * median_nearest_neighbor_spacing(scene.points));
  }

  const double edge_length = median_edge_length(mesh);
  for (std::size_t c = 0; c < cycles.size(); ++c) {
    Ground_truth_hole hole;
    hole.id = static_cast<std::int64_t>(c);
    hole.type = border_type(mesh, vertices, normals, cycles[c], edge_length);
    hole.rim = rims[c];
    hole.match_by_rim = !hole.rim.empty();
    hole.shape = "border cycle of " + std::to_string(cycles[c].size()) + " vertices";
    if (hole.rim.empty())
      scene.warnings.push_back("border cycle " + std::to_string(c) +
                               " has no sample within the rim band; add samples");
    scene.ground_truth.holes.push_back(std::move(hole));
  }
  if (cycles.empty())
    scene.warnings.push_back("the mesh has no border: every detected point is a false positive");
  return scene;
}

} // namespace holes3d::tools
