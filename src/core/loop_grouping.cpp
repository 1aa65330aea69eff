#include "loop_grouping.h"

#include <holes3d/internal/disjoint_sets.h>

#include <algorithm>
#include <cstdint>
#include <tuple>

namespace holes3d::internal {

namespace {

/// Per loop, its group's representative (the group's first loop).
std::vector<std::size_t> group_overlapping(const std::vector<Loop_boundary>& boundaries,
                                           std::size_t n)
{
  Disjoint_sets<> groups(boundaries.size());
  std::vector<std::vector<std::uint32_t>> loops_at(n);
  for (std::size_t i = 0; i < boundaries.size(); ++i)
    for (Point_id p : boundaries[i].vertices)
      loops_at[p].push_back(static_cast<std::uint32_t>(i));
  for (std::size_t i = 0; i < boundaries.size(); ++i) {
    std::vector<std::uint32_t> shared;
    for (Point_id p : boundaries[i].vertices)
      for (std::uint32_t j : loops_at[p])
        if (j > i)
          shared.push_back(j);
    std::sort(shared.begin(), shared.end());
    for (std::size_t a = 0; a < shared.size();) {
      std::size_t b = a;
      while (b < shared.size() && shared[b] == shared[a])
        ++b;
      if (2 * (b - a) >=
          std::min(boundaries[i].vertices.size(), boundaries[shared[a]].vertices.size()))
        groups.unite(i, shared[a]);
      a = b;
    }
  }
  std::vector<std::size_t> group(boundaries.size());
  for (std::size_t i = 0; i < boundaries.size(); ++i)
    group[i] = groups.find(i);
  return group;
}

} // namespace

std::vector<Detected_loop> group_boundary_loops(const std::vector<std::vector<Point_id>>& loops,
                                                Loop_judge& judge, std::size_t number_of_points,
                                                const Boundary_components& components,
                                                double notch_fraction,
                                                std::vector<std::vector<Point_id>>& notches)
{
  std::vector<Loop_boundary> measured;
  std::vector<Loop_verdict> verdicts;
  std::vector<Loop_boundary> boundaries = judge.measure(loops);
  for (std::size_t i = 0; i < loops.size(); ++i) {
    Loop_boundary& boundary = boundaries[i];
    const Loop_verdict verdict = judge.judge(boundary.metrics, judge.local_spacing(loops[i]));
    if (verdict == Loop_verdict::no_gap)
      continue;
    if (verdict == Loop_verdict::hole &&
        is_border_notch(boundary.vertices, components, notch_fraction)) {
      notches.push_back(std::move(boundary.vertices));
      continue;
    }
    measured.push_back(std::move(boundary));
    verdicts.push_back(verdict);
  }
  const std::vector<std::size_t> group = group_overlapping(measured, number_of_points);
  std::vector<std::size_t> best(measured.size(), measured.size());
  const auto better = [&](std::size_t x, std::size_t y) {
    const Loop_metrics &mx = measured[x].metrics, &my = measured[y].metrics;
    return std::make_tuple(!mx.closed, -mx.empty_radius, -mx.area, mx.length, x) <
           std::make_tuple(!my.closed, -my.empty_radius, -my.area, my.length, y);
  };
  for (std::size_t i = 0; i < measured.size(); ++i) {
    std::size_t& b = best[group[i]];
    if (b == measured.size() || better(i, b))
      b = i;
  }
  std::vector<Detected_loop> result;
  for (std::size_t g = 0; g < measured.size(); ++g) {
    if (best[g] == measured.size())
      continue;
    Detected_loop loop;
    loop.search = std::move(measured[best[g]]);
    loop.type = verdicts[best[g]] == Loop_verdict::outer ? Loop_type::outer : Loop_type::unknown;
    result.push_back(std::move(loop));
  }
  return result;
}

} // namespace holes3d::internal
