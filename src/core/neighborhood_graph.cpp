#include <holes3d/core/neighborhood_graph.h>

#include <holes3d/core/nearest_neighbors.h>

#include "parallel_for.h"
#include "release_memory.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Fuzzy_sphere.h>
#include <CGAL/Orthogonal_k_neighbor_search.h>
#include <CGAL/Search_traits_3.h>
#include <CGAL/Search_traits_adapter.h>
#include <CGAL/Spatial_sort_traits_adapter_3.h>
#include <CGAL/hilbert_sort.h>
#include <CGAL/property_map.h>

#include <boost/iterator/counting_iterator.hpp>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <iterator>
#include <limits>
#include <numeric>
#include <stdexcept>
#include <string>
#include <utility>

namespace holes3d {

Neighborhood_graph::Neighborhood_graph(std::vector<std::size_t> offsets,
                                       std::vector<Point_id> neighbors)
    : offsets_(std::move(offsets)), neighbors_(std::move(neighbors))
{
  if (offsets_.empty() || offsets_.front() != 0 || offsets_.back() != neighbors_.size())
    throw std::invalid_argument("Neighborhood_graph: offsets do not describe the neighbour array");
}

namespace {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point_3 = Kernel::Point_3;
using Point_map = CGAL::Pointer_property_map<Point_3>::const_type;
using Traits = CGAL::Search_traits_adapter<Point_id, Point_map, CGAL::Search_traits_3<Kernel>>;
using K_neighbor_search = CGAL::Orthogonal_k_neighbor_search<Traits>;
using Tree = K_neighbor_search::Tree;
using Fuzzy_sphere = CGAL::Fuzzy_sphere<Traits>;

// Points per kd-tree leaf: with 26 nearest asked for, leaves of 20 made the searches 2-4 % faster
// than CGAL's default of 10 (1M and 300k planes; 5, 32 and 48 were slower).
constexpr unsigned int tree_bucket_size = 20;

// The number of nearest points (the query itself included) that CGAL's compute_average_spacing
// averages over for its default of 6 neighbours.
constexpr std::size_t spacing_neighbors = 6;

void check_radius(const Neighborhood_options& options)
{
  if (!(options.epsilon >= 0) || !std::isfinite(options.epsilon))
    throw std::invalid_argument("build_neighborhood: epsilon must be finite and >= 0, got " +
                                std::to_string(options.epsilon));
  if (!(options.epsilon_factor > 0) || !std::isfinite(options.epsilon_factor))
    throw std::invalid_argument("build_neighborhood: epsilon_factor must be finite and > 0, got " +
                                std::to_string(options.epsilon_factor));
}

} // namespace

struct Nearest_neighbors::Search
{
  std::size_t k = 0; // min(k_, n - 1)
  // The tree holds the points in Hilbert order: slot j holds point order[j].
  std::vector<Point_id> order;
  std::vector<Point_3> cgal_points;
  Point_map point_map;
  std::unique_ptr<Tree> tree;
  // Per slot, the slots of its `kept` nearest others in (distance, id) order.
  std::size_t kept = 0;
  std::vector<Point_id> nearest;
};

Nearest_neighbors::Nearest_neighbors(const Point_coordinates& points, std::size_t k,
                                     Execution execution, Point_order point_order)
    : points_(&points), k_(k), search_(std::make_unique<Search>())
{
  if (points.size() < 2)
    throw std::invalid_argument("build_neighborhood: needs at least 2 points, got " +
                                std::to_string(points.size()));
  if (points.size() > std::size_t(std::numeric_limits<Point_id>::max()))
    throw std::invalid_argument("build_neighborhood: too many points for 32-bit ids");
  if (k == 0)
    throw std::invalid_argument("build_neighborhood: k must be at least 1");
  Search& s = *search_;
  const std::size_t n = points.size();
  s.k = std::min(k, n - 1);

  // The tree holds the points in Hilbert order and the queries run in that order: scans come
  // shuffled, and neighbouring queries then touch neighbouring memory. Points in a spatial
  // order already keep it (sorting them again took 0.2 s at 1M). Everything stored below is
  // indexed by point id, so the order never shows.
  s.cgal_points.reserve(n);
  for (const auto& p : points)
    s.cgal_points.emplace_back(p[0], p[1], p[2]);
  s.order.resize(n);
  if (point_order == Point_order::spatial) {
    std::iota(s.order.begin(), s.order.end(), Point_id(0));
  } else {
    std::vector<std::size_t> hilbert(n); // the adapter's key type
    std::iota(hilbert.begin(), hilbert.end(), std::size_t(0));
    CGAL::hilbert_sort(
        hilbert.begin(), hilbert.end(),
        CGAL::Spatial_sort_traits_adapter_3<Kernel, Point_map>(Point_map(s.cgal_points.data())),
        CGAL::Hilbert_sort_middle_policy());
    s.order.assign(hilbert.begin(), hilbert.end());
    internal::release_memory(hilbert);
    for (std::size_t j = 0; j < n; ++j)
      s.cgal_points[j] =
          Point_3(points[s.order[j]][0], points[s.order[j]][1], points[s.order[j]][2]);
  }
  const std::vector<Point_id>& order = s.order;
  s.point_map = Point_map(s.cgal_points.data());
  s.tree = std::make_unique<Tree>(boost::counting_iterator<Point_id>(0),
                                  boost::counting_iterator<Point_id>(static_cast<Point_id>(n)),
                                  Tree::Splitter(tree_bucket_size), Traits(s.point_map));
  // Before the concurrent queries (the tree builds lazily otherwise); its halves in parallel.
  if (execution == Execution::parallel)
    s.tree->template build<CGAL::Parallel_if_available_tag>();
  else
    s.tree->build();
  const K_neighbor_search::Distance distance(s.point_map);

  // One k-nearest search per point: the per-point spacing, CGAL's definition (the mean distance
  // to the 7 nearest points, the query itself included), and the k + 1 nearest others in
  // (distance, id) order, kept for the graph.
  s.kept = std::min(n - 1, std::max(s.k + 1, spacing_neighbors));
  const std::size_t kept = s.kept;
  s.nearest.resize(n * kept);
  std::vector<double> spacing(n);
  internal::parallel_for(n, execution, [&](std::size_t j) {
    const Point_id i = order[j];
    // Unsorted: the order below is ours.
    K_neighbor_search search(*s.tree, s.cgal_points[j], static_cast<unsigned int>(kept + 1), 0,
                             true, distance, false);
    std::vector<std::pair<double, Point_id>> by_distance;
    by_distance.reserve(kept + 1);
    bool self_seen = false;
    for (const auto& neighbor : search) {
      // The query itself, or a duplicate of it in its place when the search returned kept + 1
      // others: either way one distance 0 stands for the query.
      if (neighbor.first == j) {
        self_seen = true;
        continue;
      }
      // From the tree's copies, which lie in Hilbert order near the query's: the same doubles
      // as the points' and the same sum as internal::squared_distance, without a cache miss
      // per neighbour of a shuffled cloud.
      by_distance.emplace_back(
          CGAL::squared_distance(s.cgal_points[j], s.cgal_points[neighbor.first]), neighbor.first);
    }
    std::sort(by_distance.begin(), by_distance.end(), [&order](const auto& a, const auto& b) {
      return a.first < b.first || (a.first == b.first && order[a.second] < order[b.second]);
    });
    if (!self_seen)
      by_distance.pop_back();
    double sum = 0;
    const std::size_t used = std::min(spacing_neighbors, by_distance.size());
    for (std::size_t r = 0; r < used; ++r)
      sum += std::sqrt(by_distance[r].first);
    spacing[i] = sum / static_cast<double>(used + 1);
    for (std::size_t r = 0; r < kept; ++r)
      s.nearest[j * kept + r] = by_distance[r].second;
  });
  double spacing_sum = 0;
  for (double value : spacing)
    spacing_sum += value;
  average_spacing_ = spacing_sum / static_cast<double>(n);
}

Nearest_neighbors::Nearest_neighbors(Nearest_neighbors&&) noexcept = default;
Nearest_neighbors& Nearest_neighbors::operator=(Nearest_neighbors&&) noexcept = default;
Nearest_neighbors::~Nearest_neighbors() = default;

void Nearest_neighbors::append_points_near(Point_id p, double radius,
                                           std::vector<Point_id>& out) const
{
  if (!search_)
    throw std::logic_error("Nearest_neighbors: used up by build_neighborhood");
  const Search& s = *search_;
  const auto& c = (*points_)[p];
  const std::size_t first = out.size();
  // Widened a little: the tree's distances may round the other way from the caller's.
  s.tree->search(std::back_inserter(out),
                 Fuzzy_sphere(Point_3(c[0], c[1], c[2]), radius * (1 + 1e-9) + 1e-300, 0,
                              Traits(s.point_map)));
  for (std::size_t r = first; r < out.size(); ++r)
    out[r] = s.order[out[r]];
}

Neighborhood build_neighborhood(const Point_coordinates& points,
                                const Neighborhood_options& options, Execution execution,
                                Point_order order)
{
  check_radius(options);
  return build_neighborhood(Nearest_neighbors(points, options.k, execution, order), options,
                            execution);
}

Neighborhood build_neighborhood(Nearest_neighbors&& nearest_neighbors,
                                const Neighborhood_options& options, Execution execution)
{
  check_radius(options);
  if (!nearest_neighbors.search_)
    throw std::invalid_argument("build_neighborhood: the nearest neighbours were used already");
  if (options.k != nearest_neighbors.k())
    throw std::invalid_argument("build_neighborhood: k " + std::to_string(options.k) +
                                ", but the nearest neighbours were found for k " +
                                std::to_string(nearest_neighbors.k()));
  const Point_coordinates& points = nearest_neighbors.points();
  const std::size_t n = points.size();
  Neighborhood result;
  // Everything up to the last step runs on slots (the tree's Hilbert order) instead of ids: a
  // point's neighbours then lie near it in memory, and a shuffled cloud costs no cache miss per
  // edge. Rows are sorted by slot; most are the k nearest, kept in one array, the others hold
  // more and are kept on their own.
  const std::size_t k = std::min(options.k, n - 1);
  std::vector<Point_id> nearest_rows(n * k);
  std::vector<std::vector<Point_id>> wider_rows(n);
  std::vector<Point_id> order;
  { // The tree and the nearest lists are freed before the graph is assembled.
    const std::unique_ptr<Nearest_neighbors::Search> used_up = std::move(nearest_neighbors.search_);
    const Nearest_neighbors::Search& s = *used_up;
    const std::vector<Point_3>& cgal_points = s.cgal_points;
    const Tree& tree = *s.tree;
    const Point_map point_map = s.point_map;
    const std::size_t kept = s.kept;
    result.scale.average_spacing = nearest_neighbors.average_spacing();
    result.scale.k = k;
    result.scale.epsilon = options.epsilon > 0
                               ? options.epsilon
                               : options.epsilon_factor * result.scale.average_spacing;
    const double epsilon = result.scale.epsilon;

    // N_eps(p) u N_k(p), the k nearest taken in (distance, id) order so that ties do not depend on
    // the tree. When the k-th nearest is strictly closer than the next one and farther than
    // epsilon, the k nearest hold the whole ball and no tie crosses the k-th place: the scale
    // pass's list is the row (the common case for k = 24). Otherwise a ball search over
    // max(epsilon, k-th distance) gathers every candidate. Search radii are widened a little;
    // membership is decided on our own squared distances (of the same doubles).
    const double epsilon2 = epsilon * epsilon;
    internal::parallel_for(n, execution, [&](std::size_t j) {
      const Point_id* list = s.nearest.data() + j * kept;
      const auto d2 = [&](std::size_t r) {
        return CGAL::squared_distance(cgal_points[j], cgal_points[list[r]]);
      };
      if (kept > k && d2(k - 1) > epsilon2 && d2(k - 1) < d2(k)) {
        Point_id* row = nearest_rows.data() + j * k;
        std::copy(list, list + k, row);
        std::sort(row, row + k);
        return;
      }
      const double kth = std::sqrt(d2(k - 1));
      std::vector<Point_id> candidates;
      tree.search(std::back_inserter(candidates),
                  Fuzzy_sphere(cgal_points[j], std::max(epsilon, kth) * (1 + 1e-9) + 1e-300, 0,
                               Traits(point_map)));
      std::vector<std::pair<double, Point_id>> by_distance;
      for (Point_id slot : candidates)
        if (slot != j)
          by_distance.emplace_back(CGAL::squared_distance(cgal_points[j], cgal_points[slot]), slot);
      std::sort(by_distance.begin(), by_distance.end(), [&s](const auto& a, const auto& b) {
        return a.first < b.first || (a.first == b.first && s.order[a.second] < s.order[b.second]);
      });
      std::vector<Point_id>& row = wider_rows[j];
      for (std::size_t r = 0; r < by_distance.size(); ++r)
        if (r < k || by_distance[r].first <= epsilon2)
          row.push_back(by_distance[r].second);
      std::sort(row.begin(), row.end());
    });
    order = std::move(used_up->order);
  }
  const auto row_of = [&](std::size_t j) {
    const bool wider = !wider_rows[j].empty();
    const Point_id* first = wider ? wider_rows[j].data() : nearest_rows.data() + j * k;
    return std::make_pair(first, first + (wider ? wider_rows[j].size() : k));
  };

  // Symmetrise: t in row j or j in row t. The one-way edges (j in no row of t) are found once,
  // counted per target and kept per thread; row j and the edges into j are then placed, those
  // by atomic cursors (their order does not matter: each row is sorted at the end).
  const auto one_way = [&](Point_id from, Point_id to) {
    const auto [first, last] = row_of(to);
    return !std::binary_search(first, last, from);
  };
  std::vector<std::atomic<std::uint32_t>> incoming(n);
  for (auto& count : incoming)
    count.store(0, std::memory_order_relaxed);
  std::vector<std::size_t> slot_offsets(n + 1, 0);
  std::vector<Point_id> slot_neighbors;
  { // The one-way edges (about 9 % of the rows' entries) are freed once placed.
    using Directed_edge = std::pair<Point_id, Point_id>; // (into, from)
    internal::Per_thread<std::vector<Directed_edge>> one_way_edges(
        [] { return std::vector<Directed_edge>(); });
    internal::parallel_for(n, execution, [&](std::size_t j) {
      const auto [first, last] = row_of(j);
      for (const Point_id* t = first; t != last; ++t)
        if (one_way(static_cast<Point_id>(j), *t)) {
          incoming[*t].fetch_add(1, std::memory_order_relaxed);
          one_way_edges.local().emplace_back(*t, static_cast<Point_id>(j));
        }
    });
    for (std::size_t j = 0; j < n; ++j) {
      const auto [first, last] = row_of(j);
      slot_offsets[j + 1] =
          slot_offsets[j] + std::size_t(last - first) + incoming[j].load(std::memory_order_relaxed);
    }
    slot_neighbors.resize(slot_offsets[n]);
    internal::parallel_for(n, execution, [&](std::size_t j) {
      const auto [first, last] = row_of(j);
      std::copy(first, last, slot_neighbors.begin() + static_cast<std::ptrdiff_t>(slot_offsets[j]));
    });
    for (const std::vector<Directed_edge>& edges : one_way_edges)
      internal::parallel_for(edges.size(), execution, [&](std::size_t e) {
        const auto [into, from] = edges[e];
        slot_neighbors[slot_offsets[into + 1] -
                       incoming[into].fetch_sub(1, std::memory_order_relaxed)] = from;
      });
  }
  internal::release_memory(nearest_rows);
  internal::release_memory(wider_rows);
  internal::release_memory(incoming);

  // Points queried as given (Point_order::spatial) have their ids for slots: each row is only
  // sorted, in place, without a renamed copy of the graph.
  bool slots_are_ids = true;
  for (std::size_t j = 0; j < n && slots_are_ids; ++j)
    slots_are_ids = order[j] == j;
  if (slots_are_ids) {
    internal::parallel_for(n, execution, [&](std::size_t j) {
      std::sort(slot_neighbors.begin() + static_cast<std::ptrdiff_t>(slot_offsets[j]),
                slot_neighbors.begin() + static_cast<std::ptrdiff_t>(slot_offsets[j + 1]));
    });
    result.graph = Neighborhood_graph(std::move(slot_offsets), std::move(slot_neighbors));
    return result;
  }
  // From slots to ids: each row moves to its point's place, its slots turned into ids.
  std::vector<Point_id> slot_of(n);
  for (std::size_t j = 0; j < n; ++j)
    slot_of[order[j]] = static_cast<Point_id>(j);
  std::vector<std::size_t> offsets(n + 1, 0);
  for (std::size_t i = 0; i < n; ++i)
    offsets[i + 1] = offsets[i] + slot_offsets[slot_of[i] + 1] - slot_offsets[slot_of[i]];
  std::vector<Point_id> neighbors(offsets[n]);
  internal::parallel_for(n, execution, [&](std::size_t i) {
    const std::size_t j = slot_of[i];
    const auto row = neighbors.begin() + static_cast<std::ptrdiff_t>(offsets[i]);
    std::transform(slot_neighbors.begin() + static_cast<std::ptrdiff_t>(slot_offsets[j]),
                   slot_neighbors.begin() + static_cast<std::ptrdiff_t>(slot_offsets[j + 1]), row,
                   [&order](Point_id t) { return order[t]; });
    std::sort(row, neighbors.begin() + static_cast<std::ptrdiff_t>(offsets[i + 1]));
  });
  result.graph = Neighborhood_graph(std::move(offsets), std::move(neighbors));
  return result;
}

} // namespace holes3d
