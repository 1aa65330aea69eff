// The detection pipeline (ALGORITHMS.md sections 0-6). Loops come from the boundary graph
// (features); the minimal 1-cycles (topology) seed the search and give each hole they see its
// minimal and constricted boundaries. A loop is an outer border when data fill it, a hole when
// it surrounds a gap wider than the sampling's own; otherwise (a sliver between two strands of
// one rim band, a gap of random sampling) it is dropped.
#include <holes3d/core/hole_detection.h>

#include <holes3d/core/loop_extraction.h>
#include <holes3d/core/rips_complex_2.h>
#include <holes3d/core/topological_boundary.h>

#include <holes3d/internal/clamped_index.h>
#include <holes3d/internal/disjoint_sets.h>
#include <holes3d/internal/plane_projection.h>
#include <holes3d/internal/vector_3.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <iomanip>
#include <limits>
#include <numeric>
#include <sstream>
#include <stdexcept>

namespace holes3d {

const char* to_string(Detection_method method)
{
  switch (method) {
  case Detection_method::combined:
    return "combined";
  case Detection_method::feature:
    return "feature";
  case Detection_method::topological:
    return "topological";
  }
  return "?";
}

const char* to_string(Hole_plane plane)
{
  switch (plane) {
  case Hole_plane::boundary:
    return "boundary";
  case Hole_plane::opening:
    return "opening";
  }
  return "?";
}

const char* to_string(Boundary_kind kind)
{
  switch (kind) {
  case Boundary_kind::tightest:
    return "tightest";
  case Boundary_kind::minimal:
    return "minimal";
  case Boundary_kind::search:
    return "search";
  case Boundary_kind::constricted:
    return "constricted";
  }
  return "?";
}

namespace {

constexpr std::int32_t no_loop = -1;

/// Records the stages' durations and announces each start.
class Stages
{
public:
  Stages(const Detection_options& options, Detection& detection)
      : options_(options), detection_(detection)
  {
  }
  void start(const std::string& name)
  {
    stop();
    name_ = name;
    begin_ = std::chrono::steady_clock::now();
    if (options_.progress)
      options_.progress(name);
  }
  void stop()
  {
    if (name_.empty())
      return;
    const std::chrono::duration<double> elapsed = std::chrono::steady_clock::now() - begin_;
    detection_.seconds.emplace_back(name_, elapsed.count());
    name_.clear();
  }

private:
  const Detection_options& options_;
  Detection& detection_;
  std::string name_;
  std::chrono::steady_clock::time_point begin_;
};

void check_unit_interval(double value, const char* name)
{
  if (!(value >= 0 && value <= 1))
    throw std::invalid_argument(std::string("detect_holes: ") + name + " must be in [0, 1], got " +
                                std::to_string(value));
}

/// The coefficient of variation of the nearest-neighbour distances.
double sampling_irregularity(const Point_coordinates& points, const Neighborhood_graph& graph)
{
  double sum = 0, squares = 0;
  std::size_t count = 0;
  for (std::size_t p = 0; p < points.size(); ++p) {
    double nearest = std::numeric_limits<double>::infinity();
    for (Point_id q : graph.neighbors(static_cast<Point_id>(p))) {
      nearest = std::min(nearest, internal::distance(points[p], points[q]));
    }
    if (std::isfinite(nearest)) {
      sum += nearest;
      squares += nearest * nearest;
      ++count;
    }
  }
  if (count == 0 || sum == 0)
    return 0;
  const double mean = sum / double(count);
  return std::sqrt(std::max(0.0, squares / double(count) - mean * mean)) / mean;
}

std::size_t count_boundary_points(const std::vector<Point_id>& loop,
                                  const Boundary_classification& classification)
{
  std::size_t count = 0;
  for (Point_id p : loop)
    count += classification.is_boundary[p];
  return count;
}

/// Keeps the first occurrence of each id.
std::vector<Point_id> unique_in_order(const std::vector<Point_id>& ids, std::size_t n)
{
  std::vector<char> seen(n, 0);
  std::vector<Point_id> result;
  for (Point_id p : ids)
    if (!seen[p]) {
      seen[p] = 1;
      result.push_back(p);
    }
  return result;
}

/// What a loop bounds (see Loop_metrics).
enum class Loop_verdict { hole, outer, no_gap };

/// `irregularity`: of the sampling (Detection::sampling_irregularity); `local_spacing`: the
/// mean r_p of the loop's vertices.
Loop_verdict judge(const Loop_metrics& metrics, const Detection_options& options,
                   double irregularity, double local_spacing)
{
  // A border around data encloses at least a strip of data half a spacing wide (its length x
  // spacing / 4: thinner than the sampling resolves); a zigzag across a rim band or a noise
  // cycle encloses next to nothing, and its one or two interior points fill that.
  const bool encloses_area = 4 * metrics.area >= metrics.length * local_spacing;
  if (encloses_area &&
      (metrics.interior_occupancy > options.outer_occupancy || metrics.data_side > 0.5))
    return Loop_verdict::outer;
  // A sliver, or a gap of the sampling itself: random sampling leaves empty circles of about
  // one r_p, a mesh's vertices none; how wide they get grows with the irregularity.
  if (metrics.empty_radius < options.min_hole_radius_factor * irregularity * local_spacing)
    return Loop_verdict::no_gap;
  return Loop_verdict::hole;
}

/// A cycle has no first vertex: start it after its shortest step, so a reader that checks only
/// the step from the last vertex back to the first sees the tightest one.
std::vector<Point_id> rotate_to_shortest_closing_step(std::vector<Point_id> loop,
                                                      const Point_coordinates& points)
{
  const std::size_t m = loop.size();
  std::size_t best = 0;
  double shortest = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < m; ++i) {
    const double d = internal::squared_distance(points[loop[i]], points[loop[(i + 1) % m]]);
    if (d < shortest) {
      shortest = d;
      best = (i + 1) % m;
    }
  }
  std::rotate(loop.begin(), loop.begin() + static_cast<std::ptrdiff_t>(best), loop.end());
  return loop;
}

/// Loops that share at least half the vertices of the smaller are one boundary.
std::vector<std::size_t> group_overlapping(const std::vector<Hole_boundary>& boundaries,
                                           std::size_t n)
{
  const auto loops = [&boundaries](std::size_t i) -> const std::vector<Point_id>& {
    return boundaries[i].vertices;
  };
  internal::Disjoint_sets groups(boundaries.size());
  std::vector<std::vector<std::uint32_t>> loops_at(n);
  for (std::size_t i = 0; i < boundaries.size(); ++i)
    for (Point_id p : loops(i))
      loops_at[p].push_back(static_cast<std::uint32_t>(i));
  for (std::size_t i = 0; i < boundaries.size(); ++i) {
    std::vector<std::uint32_t> shared;
    for (Point_id p : loops(i))
      for (std::uint32_t j : loops_at[p])
        if (j > i)
          shared.push_back(j);
    std::sort(shared.begin(), shared.end());
    for (std::size_t a = 0; a < shared.size();) {
      std::size_t b = a;
      while (b < shared.size() && shared[b] == shared[a])
        ++b;
      if (2 * (b - a) >= std::min(loops(i).size(), loops(shared[a]).size()))
        groups.unite(i, shared[a]);
      a = b;
    }
  }
  std::vector<std::size_t> group(boundaries.size());
  for (std::size_t i = 0; i < boundaries.size(); ++i)
    group[i] = groups.find(i);
  return group;
}

/// The fraction of `cycle`'s vertices on `loop_of_point == index` or next to such a point.
double fraction_near(const std::vector<Point_id>& cycle, const Neighborhood_graph& graph,
                     const std::vector<std::int32_t>& loop_of_point, std::int32_t index)
{
  std::size_t near = 0;
  for (Point_id p : cycle) {
    bool found = loop_of_point[p] == index;
    for (Point_id q : graph.neighbors(p))
      found = found || loop_of_point[q] == index;
    near += found;
  }
  return cycle.empty() ? 0 : double(near) / double(cycle.size());
}

/// Whether `cycle` winds once around the axis of `loop` (the normal of its least-squares plane
/// through its centroid) without leaving its radius (plus `margin`): the same through-hole
/// further along its axis (down a bore's wall, along a pipe), not a hole of its own.
bool winds_around_axis(const std::vector<Point_id>& cycle, const std::vector<Point_id>& loop,
                       const Point_coordinates& points, double margin)
{
  const internal::Plane_frame frame = internal::fit_plane(points, loop);
  double radius = 0;
  for (Point_id p : loop) {
    const internal::Point_2 q = frame.project(points[p]);
    radius = std::max(radius, std::hypot(q.x(), q.y()));
  }
  double turned = 0;
  for (std::size_t i = 0; i < cycle.size(); ++i) {
    const internal::Point_2 a = frame.project(points[cycle[i]]);
    const internal::Point_2 b = frame.project(points[cycle[(i + 1) % cycle.size()]]);
    if (std::hypot(a.x(), a.y()) > radius + margin)
      return false;
    turned += std::atan2(a.x() * b.y() - a.y() * b.x(), a.x() * b.x() + a.y() * b.y());
  }
  return std::lround(std::abs(turned) / (2 * 3.14159265358979323846)) == 1;
}

/// The hole's opening (see Hole_plane::opening), or null when the reported boundary is a
/// 1-cycle itself or no 1-cycle goes around the same hole.
const std::vector<Point_id>* opening_of(const Detected_hole& hole, const Point_coordinates& points,
                                        double margin)
{
  if (hole.chosen != Boundary_kind::search)
    return nullptr;
  for (const std::optional<Hole_boundary>* cycle : {&hole.constricted, &hole.minimal})
    if (*cycle && (*cycle)->metrics.closed &&
        winds_around_axis((*cycle)->vertices, hole.search->vertices, points, margin))
      return &(*cycle)->vertices;
  return nullptr;
}

/// The boundary `kind` of `hole`, or null when it has none (or kind is `tightest`).
const Hole_boundary* boundary_of(const Detected_hole& hole, Boundary_kind kind)
{
  const std::optional<Hole_boundary>* boundary = kind == Boundary_kind::search    ? &hole.search
                                                 : kind == Boundary_kind::minimal ? &hole.minimal
                                                 : kind == Boundary_kind::constricted
                                                     ? &hole.constricted
                                                     : nullptr;
  return boundary && *boundary ? &**boundary : nullptr;
}

/// The boundary `kind` when the hole has it; `tightest`: the shortest closed boundary with at
/// least 90 % of its vertices boundary points (on the rim, not cutting through data); if none
/// is, the first closed one of search loop, minimal and constricted cycle (the minimal cycle
/// keeps every epsilon-step of the rim; the constricted one jumps along the long max-angle
/// shortcuts); if none is closed, the first of them the hole has.
Boundary_kind choose(const Detected_hole& hole, Boundary_kind kind,
                     const Boundary_classification& classification)
{
  if (kind != Boundary_kind::tightest && boundary_of(hole, kind))
    return kind;
  std::optional<Boundary_kind> best;
  double best_length = std::numeric_limits<double>::infinity();
  for (Boundary_kind k :
       {Boundary_kind::search, Boundary_kind::constricted, Boundary_kind::minimal}) {
    const Hole_boundary* boundary = boundary_of(hole, k);
    if (!boundary || !boundary->metrics.closed)
      continue;
    const std::size_t on_rim = count_boundary_points(boundary->vertices, classification);
    if (10 * on_rim >= 9 * boundary->vertices.size() && boundary->metrics.length < best_length) {
      best = k;
      best_length = boundary->metrics.length;
    }
  }
  if (best)
    return *best;
  const Boundary_kind fallback[] = {Boundary_kind::search, Boundary_kind::minimal,
                                    Boundary_kind::constricted};
  for (Boundary_kind k : fallback)
    if (boundary_of(hole, k) && boundary_of(hole, k)->metrics.closed)
      return k;
  for (Boundary_kind k : fallback)
    if (boundary_of(hole, k))
      return k;
  return Boundary_kind::search;
}

std::string fixed(double value, int digits)
{
  std::ostringstream text;
  text << std::fixed << std::setprecision(digits) << value;
  return text.str();
}

std::string count_of(std::size_t count, const char* singular, const char* plural)
{
  return std::to_string(count) + " " + (count == 1 ? singular : plural);
}

std::vector<std::string> detection_warnings(const Detection& detection,
                                            const Point_coordinates& points,
                                            const Neighborhood_graph& graph)
{
  std::vector<std::string> warnings;
  // The k nearest are always neighbours; a point none of them is within epsilon of has no
  // edge in the complex and no boundary criteria worth the name.
  std::size_t isolated = 0;
  for (std::size_t p = 0; p < points.size(); ++p) {
    const auto row = graph.neighbors(static_cast<Point_id>(p));
    isolated += std::none_of(row.begin(), row.end(), [&](Point_id q) {
      return internal::distance(points[p], points[q]) <= detection.scale.epsilon;
    });
  }
  if (isolated > 0)
    warnings.push_back(count_of(isolated, "point has", "points have") +
                       " no neighbour within the radius: isolated points lie on no loop");
  if (detection.beta_0 && *detection.beta_0 > 1)
    warnings.push_back("the cloud falls into " + std::to_string(*detection.beta_0) +
                       " pieces at the radius: holes are found in each piece, none between them");
  if (!detection.open_chains.empty())
    warnings.push_back(
        count_of(detection.open_chains.size(), "boundary chain closes", "boundary chains close") +
        " no loop (a broken border): reported as boundary points, not as holes");
  for (std::size_t h = 0; h < detection.holes.size(); ++h) {
    const Detected_hole& hole = detection.holes[h];
    if (!hole.boundary().metrics.closed)
      warnings.push_back("hole " + std::to_string(h) + ": its boundary is open (a step of " +
                         fixed(hole.boundary().metrics.longest_step, 4) +
                         " is longer than twice the radius)");
    if (hole.type == Loop_type::unknown)
      warnings.push_back("hole " + std::to_string(h) +
                         ": type unknown (its longest orthogonal and parallel chains hold " +
                         fixed(hole.classification.orthogonal_fraction, 2) + " and " +
                         fixed(hole.classification.parallel_fraction, 2) + " of its points)");
  }
  return warnings;
}

} // namespace

const Hole_boundary& Detected_hole::boundary() const
{
  return *boundary_of(*this, chosen);
}

Detection detect_holes_in_coordinates(const Point_coordinates& points,
                                      const Detection_options& options,
                                      const Normal_vectors* normals, Execution execution)
{
  check_unit_interval(options.threshold, "threshold");
  check_unit_interval(options.outer_occupancy, "outer_occupancy");
  if (normals && normals->size() != points.size())
    throw std::invalid_argument("detect_holes: " + std::to_string(normals->size()) +
                                " normals for " + std::to_string(points.size()) + " points");
  const std::size_t n = points.size();
  Detection detection;
  Stages stages(options, detection);

  stages.start("neighborhood");
  const Neighborhood neighborhood = build_neighborhood(points, options.neighborhood, execution);
  detection.scale = neighborhood.scale;
  detection.graph_edges = neighborhood.graph.number_of_edges();
  const double epsilon = neighborhood.scale.epsilon;
  const double spacing = neighborhood.scale.average_spacing > 0
                             ? neighborhood.scale.average_spacing
                             : epsilon / options.neighborhood.epsilon_factor;

  detection.sampling_irregularity = sampling_irregularity(points, neighborhood.graph);

  stages.start("normals");
  detection.normals = normals ? *normals : estimate_normals(points, neighborhood.graph, execution);

  stages.start("criteria");
  detection.criteria = compute_boundary_criteria(points, neighborhood.graph, detection.normals,
                                                 options.criteria, execution);
  detection.classification = classify_boundary_points(detection.criteria, options.threshold);
  std::vector<double> probabilities(n);
  for (std::size_t p = 0; p < n; ++p)
    probabilities[p] = detection.criteria[p].probability;

  std::vector<Topological_boundary> cycles;
  if (options.method != Detection_method::feature) {
    stages.start("rips");
    const Rips_complex_2 complex =
        build_rips_complex_2(points, neighborhood.graph, epsilon, execution);
    stages.start("persistence");
    const Persistence persistence = compute_persistence(complex, options.reduction, execution);
    detection.beta_0 = persistence.betti_0;
    detection.beta_1 = persistence.betti_1;
    stages.start("cycles");
    std::vector<std::array<Point_id, 2>> shortcuts(n);
    for (std::size_t p = 0; p < n; ++p)
      shortcuts[p] = detection.criteria[p].max_angle_vertices;
    cycles = extract_topological_boundaries(points, complex, persistence, execution, shortcuts);
    cycles.erase(std::remove_if(cycles.begin(), cycles.end(),
                                [](const Topological_boundary& b) { return !b.is_hole; }),
                 cycles.end());
  }

  const auto measure = [&](const std::vector<Point_id>& loop) {
    std::vector<Point_id> rotated = rotate_to_shortest_closing_step(loop, points);
    Loop_metrics metrics =
        measure_loop(points, neighborhood.graph, probabilities, rotated, spacing, 2 * epsilon);
    return Hole_boundary{std::move(rotated), metrics};
  };
  const auto local_spacing = [&](const std::vector<Point_id>& loop) {
    double sum = 0;
    for (Point_id p : loop)
      sum += detection.criteria[p].mean_distance;
    return loop.empty() ? 0.0 : sum / double(loop.size());
  };
  std::vector<Detected_hole> holes;
  if (options.method == Detection_method::topological) {
    stages.start("metrics");
    for (const Topological_boundary& cycle : cycles) {
      Detected_hole hole;
      hole.minimal = measure(cycle.minimal);
      hole.constricted = measure(cycle.constricted);
      const Loop_verdict verdict =
          judge(hole.minimal->metrics, options, detection.sampling_irregularity,
                local_spacing(cycle.minimal));
      if (verdict == Loop_verdict::no_gap)
        continue;
      hole.type = verdict == Loop_verdict::outer ? Loop_type::outer : Loop_type::unknown;
      holes.push_back(std::move(hole));
    }
  } else {
    stages.start("boundary_graph");
    const Boundary_graph graph = build_boundary_graph(
        points, detection.criteria, detection.classification, epsilon, options.graph);
    detection.boundary_graph_edges = graph.edges().size();
    detection.open_chains = extract_open_chains(
        graph, internal::clamped_index(
                   std::ceil(options.open_chain_factor * double(graph.minimum_loop_edges())),
                   std::numeric_limits<Point_id>::max()));

    stages.start("loops");
    std::vector<std::vector<Point_id>> loops;
    if (options.method == Detection_method::feature) {
      Loop_extraction extraction = extract_loops(graph);
      detection.searches = extraction.searches;
      loops = std::move(extraction.loops);
    } else {
      std::vector<Point_id> seeds;
      for (const Topological_boundary& cycle : cycles)
        for (const std::vector<Point_id>* boundary : {&cycle.minimal, &cycle.constricted})
          for (Point_id p : *boundary)
            if (graph.degree(p) > 0)
              seeds.push_back(p);
      // Seeds first; then every vertex, for what the topology cannot see.
      for (std::size_t p = 0; p < n; ++p)
        if (graph.degree(static_cast<Point_id>(p)) > 0)
          seeds.push_back(static_cast<Point_id>(p));
      Loop_extraction extraction =
          extract_loops(graph, unique_in_order(seeds, n), Start_policy::not_on_found_loop);
      detection.searches = extraction.searches;
      loops = std::move(extraction.loops);
    }

    // Each loop-closing edge's own cycle too: the search misses a rim with a short cycle
    // beside it. Duplicates are merged below.
    for (std::vector<Point_id>& loop : extract_fundamental_loops(graph))
      loops.push_back(std::move(loop));

    stages.start("metrics");
    std::vector<Hole_boundary> measured;
    std::vector<Loop_verdict> verdicts;
    for (const std::vector<Point_id>& loop : loops) {
      Hole_boundary boundary = measure(loop);
      const Loop_verdict verdict =
          judge(boundary.metrics, options, detection.sampling_irregularity, local_spacing(loop));
      if (verdict == Loop_verdict::no_gap)
        continue;
      measured.push_back(std::move(boundary));
      verdicts.push_back(verdict);
    }
    const std::vector<std::size_t> group = group_overlapping(measured, n);
    // One hole per group: the closed loop around the widest gap (of outer borders: the largest
    // area), so a loop cutting across part of the rim never stands for the hole.
    std::vector<std::size_t> best(measured.size(), measured.size());
    for (std::size_t i = 0; i < measured.size(); ++i) {
      std::size_t& b = best[group[i]];
      const auto better = [&](std::size_t x, std::size_t y) {
        const Loop_metrics &mx = measured[x].metrics, &my = measured[y].metrics;
        return std::make_tuple(!mx.closed, -mx.empty_radius, -mx.area, mx.length, x) <
               std::make_tuple(!my.closed, -my.empty_radius, -my.area, my.length, y);
      };
      if (b == measured.size() || better(i, b))
        b = i;
    }
    std::vector<std::int32_t> hole_of_point(n, no_loop);
    for (std::size_t g = 0; g < measured.size(); ++g) {
      if (best[g] == measured.size())
        continue;
      Detected_hole hole;
      hole.search = std::move(measured[best[g]]);
      hole.type = verdicts[best[g]] == Loop_verdict::outer ? Loop_type::outer : Loop_type::unknown;
      for (Point_id p : hole.search->vertices)
        hole_of_point[p] = static_cast<std::int32_t>(holes.size());
      holes.push_back(std::move(hole));
    }
    // Each topological hole joins the hole most of it lies near (several essential classes may
    // surround one hole: the first gives its boundaries, the others are the same hole). One
    // that no hole is near is kept when it surrounds a gap (judge) and either most of its
    // vertices are boundary points, a rim the boundary graph did not close (a small hole,
    // whose loop would be shorter than the loop-length rule allows), or, without a rim in the
    // cloud (a fully sampled handle or torus, thesis Fig. 3-6), its gap is wider than the
    // neighbourhoods.
    for (const Topological_boundary& cycle : cycles) {
      double best_fraction = 0.5;
      std::int32_t match = no_loop;
      for (std::size_t h = 0; h < holes.size(); ++h) {
        const double fraction = fraction_near(cycle.minimal, neighborhood.graph, hole_of_point,
                                              static_cast<std::int32_t>(h));
        if (fraction > best_fraction) {
          best_fraction = fraction;
          match = static_cast<std::int32_t>(h);
        }
      }
      // A class further along a through-hole than its rim (down a bore's wall) is that hole.
      for (std::size_t h = 0; h < holes.size() && match == no_loop; ++h)
        if (holes[h].type != Loop_type::outer && holes[h].search &&
            winds_around_axis(cycle.minimal, holes[h].search->vertices, points, 2 * spacing))
          match = static_cast<std::int32_t>(h);
      if (match != no_loop) {
        // A class beside an outer border is a gap at the border, not the border.
        Detected_hole& hole = holes[static_cast<std::size_t>(match)];
        if (!hole.minimal && hole.type != Loop_type::outer) {
          hole.minimal = measure(cycle.minimal);
          hole.constricted = measure(cycle.constricted);
        }
        continue;
      }
      Detected_hole hole;
      hole.minimal = measure(cycle.minimal);
      hole.constricted = measure(cycle.constricted);
      const Loop_metrics& metrics = hole.minimal->metrics;
      const double spacing_here = local_spacing(cycle.minimal);
      if (judge(metrics, options, detection.sampling_irregularity, spacing_here) !=
          Loop_verdict::hole)
        continue;
      hole.rimless = 2 * count_boundary_points(cycle.constricted, detection.classification) <
                     cycle.constricted.size();
      if (hole.rimless && metrics.empty_radius < options.rimless_min_radius_factor * spacing_here)
        continue;
      for (Point_id p : cycle.minimal)
        hole_of_point[p] = static_cast<std::int32_t>(holes.size());
      holes.push_back(std::move(hole));
    }
  }

  if (!holes.empty())
    stages.start("classification");
  for (Detected_hole& hole : holes) {
    hole.chosen = choose(hole, options.boundary, detection.classification);
    hole.classification = classify_hole(
        points, detection.normals, hole.boundary().vertices, options.classification,
        options.hole_plane == Hole_plane::opening ? opening_of(hole, points, 2 * spacing)
                                                  : nullptr);
    // A hole without a rim is surrounded by surface: a through-hole by definition (section 7's
    // physical), whatever the normals along a loop that may run over a crease.
    if (hole.type != Loop_type::outer)
      hole.type = hole.rimless ? Loop_type::physical : hole.classification.type;
  }
  std::sort(holes.begin(), holes.end(), [](const Detected_hole& a, const Detected_hole& b) {
    const auto& va = a.boundary().vertices;
    const auto& vb = b.boundary().vertices;
    return *std::min_element(va.begin(), va.end()) < *std::min_element(vb.begin(), vb.end());
  });
  detection.loop_of_point.assign(n, no_loop);
  std::vector<char> on_boundary(n, 0);
  for (std::size_t h = 0; h < holes.size(); ++h) {
    for (Point_id p : holes[h].boundary().vertices) {
      if (!holes[h].rimless)
        on_boundary[p] = 1;
      if (detection.loop_of_point[p] == no_loop)
        detection.loop_of_point[p] = static_cast<std::int32_t>(h);
    }
    if (holes[h].search)
      for (Point_id p : holes[h].search->vertices)
        on_boundary[p] = 1;
  }
  for (const std::vector<Point_id>& chain : detection.open_chains)
    for (Point_id p : chain)
      on_boundary[p] = 1;
  // The rim band: boundary points within two spacings of a loop vertex (a loop threads one row
  // of a rim that is often two points wide; farther boundary points are interior noise).
  {
    std::vector<char> band = on_boundary;
    for (std::size_t p = 0; p < n; ++p)
      if (on_boundary[p])
        for (Point_id q : neighborhood.graph.neighbors(static_cast<Point_id>(p)))
          if (detection.classification.is_boundary[q] &&
              internal::distance(points[p], points[q]) <= 2 * spacing)
            band[q] = 1;
    on_boundary = band;
  }
  for (std::size_t p = 0; p < n; ++p)
    if (on_boundary[p])
      detection.boundary_points.push_back(static_cast<Point_id>(p));
  detection.holes = std::move(holes);
  detection.warnings = detection_warnings(detection, points, neighborhood.graph);
  stages.stop();
  return detection;
}

} // namespace holes3d
