// holes3d.betti: the Betti numbers of the Rips 2-skeleton, as `holes3d betti` computes them
// (neighbourhood graph, Rips complex, persistence).
#include "arguments.h"
#include "arrays.h"
#include "bindings.h"
#include "run_control.h"

#include <holes3d/core/neighborhood_graph.h>
#include <holes3d/core/persistence.h>
#include <holes3d/core/rips_complex_2.h>
#include <holes3d/core/spatial_order.h>

#include <pybind11/stl.h>

#include <array>
#include <chrono>
#include <optional>
#include <vector>

namespace holes3d::python {

namespace {

struct Betti_numbers
{
  std::size_t betti_0 = 0;
  std::size_t betti_1 = 0;
  Neighborhood_scale scale;
  std::size_t graph_edges = 0;
  std::size_t edges = 0;
  std::size_t triangles = 0;
  /// The unpaired positive edges (u, v), one per independent 1-cycle.
  std::vector<std::array<Point_id, 2>> essential_edges;
  Stage_seconds seconds;
  double total_seconds = 0;
};

/// Empty when cancelled.
std::optional<Betti_numbers> compute(const Point_coordinates& caller_points,
                                     const Neighborhood_options& options, Execution execution,
                                     const Progress_callback& progress)
{
  Betti_numbers result;
  Stage_clock clock(result.seconds, progress);
  // As the command line: the stages run on the points in Hilbert order.
  if (!clock.start("order", 0))
    return std::nullopt;
  const Spatial_order order(caller_points, execution);
  const Point_coordinates points = order.arrange(caller_points);
  if (!clock.start("neighborhood", 0))
    return std::nullopt;
  const Neighborhood neighborhood =
      build_neighborhood(points, options, execution, Point_order::spatial);
  result.scale = neighborhood.scale;
  result.graph_edges = neighborhood.graph.number_of_edges();
  if (!clock.start("rips", 0.4))
    return std::nullopt;
  const Rips_complex_2 complex =
      build_rips_complex_2(points, neighborhood.graph, neighborhood.scale.epsilon, execution);
  result.edges = complex.number_of_edges();
  if (!clock.start("persistence", 0.6))
    return std::nullopt;
  const Persistence persistence = compute_persistence(complex, Reduction::optimised, execution);
  clock.stop();
  result.triangles = persistence.number_of_triangles;
  result.betti_0 = persistence.betti_0;
  result.betti_1 = persistence.betti_1;
  for (Edge_id e : persistence.essential_edges)
    result.essential_edges.push_back(
        order.original_edge(complex.edges()[e].u, complex.edges()[e].v));
  return result;
}

Betti_numbers run_betti(py::object points_object, std::optional<double> radius,
                        std::optional<long long> k, std::optional<long long> threads,
                        py::object progress)
{
  const auto start = std::chrono::steady_clock::now();
  Neighborhood_options options;
  if (radius)
    options.epsilon = positive_number("radius", *radius);
  if (k)
    options.k = positive_integer("k", *k);
  const Point_coordinates points = points_from_array(points_object);
  Run_control control(threads, std::move(progress));
  // A cancelled run raises in run(): the result is there.
  Betti_numbers result = *control.run([&](Execution execution, const Progress_callback& callback) {
    return compute(points, options, execution, callback);
  });
  result.total_seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return result;
}

} // namespace

void bind_topology(py::module_& m)
{
  py::class_<Betti_numbers>(m, "Betti_numbers",
                            "What holes3d.betti measured: the keys of `holes3d betti`'s JSON "
                            "line.")
      .def_readonly("betti_0", &Betti_numbers::betti_0,
                    "Betti number b0: connected components of the Rips complex at epsilon. "
                    "Alias: beta0.")
      .def_readonly("betti_1", &Betti_numbers::betti_1,
                    "Betti number b1: independent 1-cycles at epsilon. Alias: beta1.")
      .def_property_readonly(
          "average_spacing", [](const Betti_numbers& b) { return b.scale.average_spacing; },
          "The average spacing: mean distance to the 6 nearest neighbours.")
      .def_property_readonly(
          "epsilon", [](const Betti_numbers& b) { return b.scale.epsilon; },
          "The radius used (radius=, or 2.5 x average_spacing).")
      .def_property_readonly(
          "k", [](const Betti_numbers& b) { return b.scale.k; }, "The neighbour count used.")
      .def_readonly("graph_edges", &Betti_numbers::graph_edges, "Edges of the neighbourhood graph.")
      .def_readonly("edges", &Betti_numbers::edges, "Edges of the Rips complex.")
      .def_readonly("triangles", &Betti_numbers::triangles, "Triangles of the Rips complex.")
      .def_property_readonly(
          "essential_edges",
          [](py::object self) {
            return read_only_view(self.cast<const Betti_numbers&>().essential_edges, self);
          },
          "uint32 array (betti_1, 2): the unpaired positive edges (u, v), u < v, one per "
          "independent 1-cycle.")
      .def_property_readonly(
          "seconds",
          [](const Betti_numbers& b) { return seconds_dict(b.seconds, b.total_seconds); },
          "Dict of seconds per stage and \"total\": the whole call.")
      .def_readonly("beta0", &Betti_numbers::betti_0,
                    "The Betti number b0 (issue 14's name; holes3d betti says betti_0).")
      .def_readonly("beta1", &Betti_numbers::betti_1,
                    "The Betti number b1 (issue 14's name; holes3d betti says betti_1).")
      .def("__repr__", [](const Betti_numbers& b) {
        return "<holes3d.Betti_numbers betti_0=" + std::to_string(b.betti_0) +
               " betti_1=" + std::to_string(b.betti_1) + ">";
      });

  m.def("betti", &run_betti,
        R"doc(Betti numbers b0 and b1 of the Vietoris-Rips 2-skeleton at radius epsilon, as
`holes3d betti` computes them (symmetric k-epsilon neighbourhood graph, Rips complex,
persistence reduction over Z/2).

  points    (n, 3) array of float64 or float32, C-contiguous, finite, n >= 3.
  radius    epsilon, in the cloud's units (None: 2.5 x the average spacing).
  k         neighbours per point added to the radius neighbourhood (None: 24).
  threads   None: all cores; 1: sequential; N: at most N worker threads. Results do not
            depend on it.
  progress  None, or progress(stage, fraction) called as each stage starts; an exception
            raised in it cancels the run and propagates.

The GIL is released while the core runs; Ctrl-C is honoured as the next stage starts
(KeyboardInterrupt). Bad arrays or options raise ValueError. Returns a Betti_numbers.)doc",
        py::arg("points"), py::arg("radius") = py::none(), py::arg("k") = py::none(), py::kw_only(),
        py::arg("threads") = py::none(), py::arg("progress") = py::none());
}

} // namespace holes3d::python
