// holes3d.detect and its result: the core's Detection, its loops, boundaries, metrics and
// classification, exposed read-only under the core's names (arrays are views, no copies).
#include "arguments.h"
#include "arrays.h"
#include "bindings.h"

#include "detection_json.h"
#include "run_control.h"

#include <holes3d/core/detection.h>

#include <pybind11/stl.h>

#include <chrono>
#include <cstdio>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace holes3d::python {

py::dict options_dict(const Detection_options& options)
{
  // The very fields report.json writes (one list for both): its JSON, read by Python's json.
  return py::module_::import("json").attr("loads")(cli::options_json(options).dump());
}

py::dict seconds_dict(const Stage_seconds& stages, double total)
{
  py::dict dict;
  for (const auto& [stage, seconds] : stages) {
    const py::str key(stage);
    dict[key] = (dict.contains(key) ? dict[key].cast<double>() : 0.0) + seconds;
  }
  dict["total"] = total;
  return dict;
}

namespace {

/// One read-only array per chain, each keeping `owner` alive.
py::list chain_views(const std::vector<std::vector<Point_id>>& chains, py::handle owner)
{
  py::list views;
  for (const std::vector<Point_id>& chain : chains)
    views.append(read_only_view(chain, owner));
  return views;
}

std::string loop_repr(const Detected_loop& loop)
{
  const Loop_boundary& boundary = loop.boundary();
  char text[160];
  std::snprintf(text, sizeof text,
                "<holes3d.Detected_loop %s: %zu vertices, length %.4g, area %.4g%s>",
                to_string(loop.type), boundary.vertices.size(), boundary.metrics.length,
                boundary.metrics.area, loop.rimless ? ", rimless" : "");
  return text;
}

std::string detection_repr(const Python_detection& result)
{
  const Detection& detection = result.detection;
  std::string text =
      "<holes3d.Detection: " + std::to_string(detection.per_point.loop_of_point.size()) +
      " points, " + std::to_string(detection.loops.size()) + " loops (" +
      std::to_string(count_holes(detection)) + " holes";
  for (Loop_type type :
       {Loop_type::surface, Loop_type::physical, Loop_type::unknown, Loop_type::outer}) {
    std::size_t count = 0;
    for (const Detected_loop& loop : detection.loops)
      count += loop.type == type;
    if (count > 0)
      text += ", " + std::to_string(count) + " " + to_string(type);
  }
  return text + "), " + std::to_string(detection.per_point.boundary_points.size()) +
         " boundary points>";
}

py::object optional_size(const std::optional<std::size_t>& value)
{
  return value ? py::object(py::int_(*value)) : py::object(py::none());
}

py::list hole_list(py::object self)
{
  const py::list loops = self.attr("loops");
  py::list holes;
  for (py::handle loop : loops)
    if (loop.attr("is_hole").cast<bool>())
      holes.append(loop);
  return holes;
}

Python_detection run_detect(py::object points_object, py::object normals_object,
                            std::optional<double> radius, std::optional<long long> k,
                            std::optional<double> threshold, const std::string& method,
                            const std::string& boundary, const std::string& surface_rule,
                            const std::string& hole_plane, const std::string& rim_normals,
                            const std::string& patch_rule, const std::string& chain_rule,
                            std::optional<double> notch_fraction,
                            std::optional<double> rim_band_factor,
                            std::optional<double> structured_sampling_irregularity,
                            std::optional<double> structured_link_threshold,
                            std::optional<long long> threads, py::object progress)
{
  const auto start = std::chrono::steady_clock::now();
  Detection_options options;
  if (radius)
    options.neighborhood.epsilon = positive_number("radius", *radius);
  if (k)
    options.neighborhood.k = positive_integer("k", *k);
  if (threshold)
    options.threshold = *threshold; // the core checks the range and names it
  options.method = parse_choice<Detection_method>("method", method);
  options.boundary = parse_choice<Boundary_kind>("boundary", boundary);
  options.hole_classification.surface_rule =
      parse_choice<Surface_rule>("surface_rule", surface_rule);
  options.hole_plane = parse_choice<Hole_plane>("hole_plane", hole_plane);
  options.rim_normals = parse_choice<Rim_normals>("rim_normals", rim_normals);
  options.patch_rule = parse_choice<Patch_rule>("patch_rule", patch_rule);
  options.chain_rule = parse_choice<Chain_rule>("chain_rule", chain_rule);
  if (notch_fraction)
    options.notch_fraction = *notch_fraction; // the core checks the range and names it
  if (rim_band_factor)
    options.rim_band_factor = *rim_band_factor; // the core checks it
  if (structured_sampling_irregularity)
    options.structured_sampling_irregularity = *structured_sampling_irregularity;
  if (structured_link_threshold)
    options.structured_link_threshold = *structured_link_threshold; // the core checks it

  const Point_coordinates points = points_from_array(points_object);
  std::optional<Normal_vectors> normals;
  if (!normals_object.is_none())
    normals = normals_from_array(normals_object, points.size());

  Run_control control(threads, std::move(progress));
  Python_detection result;
  result.detection = control.run([&](Execution execution, const Progress_callback& callback) {
    return detect_holes_in_coordinates(points, options, normals ? &*normals : nullptr, execution,
                                       callback);
  });
  const std::vector<Boundary_criteria>& criteria = result.detection.per_point.criteria;
  result.probabilities.reserve(criteria.size());
  for (const Boundary_criteria& point : criteria)
    result.probabilities.push_back(point.probability);
  result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return result;
}

const char* const detect_doc =
    R"doc(The boundary loops of a point cloud, holes and the scan's outer borders, each hole classified
as a surface hole (an opening in a one-layer surface, mostly missing data) or a physical hole
(a through-hole). The core of `holes3d detect`, with its defaults: the same cloud gives the
same loops (loops.txt) and boundary points (boundary.txt).

Parameters
  points        (n, 3) array of float64 or float32, C-contiguous, finite, n >= 3 (e.g.
                np.asarray(open3d_cloud.points) as it is). Never modified; the core keeps
                its own copy (float64: one memcpy).
  normals       None: estimated (PCA of each neighbourhood); or an (n, 3) array like points,
                one normal per point, any non-zero length, unoriented (as `holes3d detect`
                uses the normals of a file that has them).
  radius        Rips radius epsilon, in the cloud's units (None: 2.5 x the average spacing).
  k             neighbours per point added to the radius neighbourhood (None: 24).
  threshold     boundary probability above which a point is a boundary candidate, in [0, 1]
                (None: 0.3).
  method        "combined": boundary-graph loops seeded by the minimal 1-cycles, plus loops
                the topology cannot see (outer borders); "feature": boundary-graph loops
                only (no Betti numbers); "topological": minimal 1-cycles only.
  boundary      which of a loop's boundaries `vertices` gives: "tightest" (the tightest
                closed one on the rim), "minimal", "search" or "constricted".
  surface_rule  "not_physical" (every hole without an orthogonal chain of 25 % is a surface
                hole) or "parallel_chain" (the thesis: a parallel chain of 25 %, else unknown).
  hole_plane    the plane of a hole's dot array: "sight" (the direction the rim's normals
                are all orthogonal to, when the loop encloses area seen along it; else as
                "opening"), "opening" (its tightest 1-cycle) or "boundary" (the reported
                boundary's own).
  rim_normals   the normals the dot array takes at a loop's vertices when they are estimated:
                "quadric" (a least-squares quadric's at the point, where it fits significantly
                better than a plane) or "plane" (the PCA normals, as in the thesis).
  patch_rule    which points cover a loop when telling an outer border from a hole:
                "projection" (every point of the patch projecting inside it) or "facing"
                (those near the loop whose normal faces along the loop's normal).
  chain_rule    which boundary-graph paths that close no loop give boundary points:
                "chain_cover" (every long branch) or "longest_path" (each component's
                longest path).
  notch_fraction  a candidate hole on a boundary-graph component more than 1 / F times its
                size is a notch of a longer border, not a hole; 0: off (None: the
                command line's default), in [0, 1].
  rim_band_factor  the candidates within this many average spacings of a loop or open chain
                are boundary points too (the rim band); 0: the vertices alone (None: the
                command line's default).
  structured_sampling_irregularity  below this sampling irregularity every candidate at
                structured_link_threshold linked to the reported boundary through such
                candidates is a boundary point too; 0: off (None: the command line's
                default).
  structured_link_threshold  on structured sampling, the lower threshold of a hysteresis:
                a point that passes the candidate test at it links to the reported boundary,
                in [0, 1] (None: the command line's default).
  threads       None: all cores; 1: sequential; N: at most N worker threads while the call
                runs (TBB's process-wide limit). Results do not depend on it.
  progress      None, or progress(stage, fraction) called as each stage starts and as the
                minimal cycles advance (fraction of the run done, in [0, 1]); an exception
                raised in it cancels the run and propagates.

The GIL is released while the core runs. Ctrl-C is honoured as the next stage starts (or the
minimal cycles advance by a tenth): the run stops and KeyboardInterrupt is raised. Bad arrays
or options raise ValueError (for the core's checks, with the message the command line prints).
Unlike `holes3d detect` there is no memory budget: a radius far above the spacing can exhaust
memory.

Returns a Detection.
)doc";

/// Appends "name: its docstring" for every property of `cls` to `text`, in definition order.
void describe_fields(py::handle cls, const std::string& title, std::string& text)
{
  const py::object fill = py::module_::import("textwrap").attr("fill");
  text += "\n" + title + "\n";
  const py::object property = py::module_::import("builtins").attr("property");
  for (const auto& [name, member] : py::dict(cls.attr("__dict__"))) {
    const std::string field = py::str(name);
    if (field.front() == '_' || !py::isinstance(member, property))
      continue;
    text += py::str(fill(member.attr("__doc__"), py::arg("width") = 96,
                         py::arg("initial_indent") = "  " + field + ": ",
                         py::arg("subsequent_indent") = "      "))
                .cast<std::string>() +
            "\n";
  }
}

} // namespace

void bind_detection(py::module_& m)
{
  py::class_<Dot_chain>(m, "Dot_chain",
                        "A maximal run of consecutive loop points, cyclic (it may wrap past the "
                        "last point).")
      .def_readonly("first", &Dot_chain::first, "Index in loop order of its first point.")
      .def_readonly("length", &Dot_chain::length, "Its number of points.")
      .def("__repr__", [](const Dot_chain& chain) {
        return "<holes3d.Dot_chain first=" + std::to_string(chain.first) +
               " length=" + std::to_string(chain.length) + ">";
      });

  py::class_<Hole_classification>(
      m, "Hole_classification",
      "Surface or physical, from the dot array of a loop's reported boundary (ALGORITHMS.md "
      "section 7).")
      .def_property_readonly(
          "type", [](const Hole_classification& c) { return to_string(c.type); },
          "\"surface\", \"physical\" or \"unknown\" (computed for outer borders too).")
      .def_property_readonly(
          "hole_normal",
          [](py::object self) {
            return read_only_view(self.cast<const Hole_classification&>().hole_normal, self);
          },
          "(3,) unit normal of the hole's plane.")
      .def_property_readonly(
          "dots",
          [](py::object self) {
            return read_only_view(self.cast<const Hole_classification&>().dots, self);
          },
          "|n_h . n_i| per point of the reported boundary, in loop order.")
      .def_readonly("orthogonal", &Hole_classification::orthogonal,
                    "The longest chain of orthogonal points (Dot_chain).")
      .def_readonly("parallel", &Hole_classification::parallel,
                    "The longest chain of parallel points (Dot_chain).")
      .def_readonly("orthogonal_fraction", &Hole_classification::orthogonal_fraction,
                    "The fraction of the loop the orthogonal chain holds.")
      .def_readonly("parallel_fraction", &Hole_classification::parallel_fraction,
                    "The fraction of the loop the parallel chain holds.");

  const auto vector_3 = [](std::array<double, 3> Loop_metrics::*field) {
    return [field](py::object self) {
      return read_only_view(self.cast<const Loop_metrics&>().*field, self);
    };
  };
  py::class_<Loop_metrics>(m, "Loop_metrics",
                           "Measures of one boundary (ALGORITHMS.md section 6, extended).")
      .def_readonly("vertex_count", &Loop_metrics::vertex_count, "Number of vertices.")
      .def_readonly("mean_probability", &Loop_metrics::mean_probability,
                    "Mean boundary probability Pi over the vertices.")
      .def_readonly("interior_points", &Loop_metrics::interior_points,
                    "Points of the surface patch the loop bounds (projected inside it).")
      .def_readonly("interior_occupancy", &Loop_metrics::interior_occupancy,
                    "Fraction of the projected polygon those points cover: near 1 for an outer "
                    "border, near 0 for a hole.")
      .def_readonly("data_side", &Loop_metrics::data_side,
                    "Which side the data lie on, in [-1, 1]: near -1 around a hole, near +1 "
                    "along an outer border.")
      .def_readonly("data_side_spread", &Loop_metrics::data_side_spread,
                    "Mean |s| of the same per-vertex sides: high with data on both sides (a "
                    "sliver).")
      .def_readonly("empty_radius", &Loop_metrics::empty_radius,
                    "Radius of the largest empty circle inside the projected loop: the hole's "
                    "radius (0 for an outer border).")
      .def_property_readonly("centre", vector_3(&Loop_metrics::centre),
                             "(3,) centre of that circle on the loop's plane: the middle of the "
                             "hole.")
      .def_readonly("length", &Loop_metrics::length,
                    "Sum of the edge lengths, the closing edge included.")
      .def_readonly("area", &Loop_metrics::area, "Area of the polygon projected on its plane.")
      .def_readonly("plane_rms", &Loop_metrics::plane_rms,
                    "RMS distance of the vertices to their least-squares plane.")
      .def_readonly("longest_step", &Loop_metrics::longest_step,
                    "Longest step between consecutive vertices, the closing step included.")
      .def_readonly("closed", &Loop_metrics::closed,
                    "At least 3 vertices and no step longer than the closure distance.")
      .def_property_readonly("plane_point", vector_3(&Loop_metrics::plane_point),
                             "(3,) a point of the vertices' least-squares plane.")
      .def_property_readonly("plane_normal", vector_3(&Loop_metrics::plane_normal),
                             "(3,) the unit normal of that plane.");

  py::class_<Loop_boundary>(m, "Loop_boundary", "One boundary of a loop, with its metrics.")
      .def_property_readonly(
          "vertices",
          [](py::object self) {
            return read_only_view(self.cast<const Loop_boundary&>().vertices, self);
          },
          "uint32 array of point ids in loop order (the first not repeated at the end).")
      .def_readonly("metrics", &Loop_boundary::metrics, "Its Loop_metrics.");

  const auto boundary_of = [](std::optional<Loop_boundary> Detected_loop::*field) {
    return [field](const Detected_loop& loop) -> const Loop_boundary* {
      const std::optional<Loop_boundary>& boundary = loop.*field;
      return boundary ? &*boundary : nullptr;
    };
  };
  const auto internal = py::return_value_policy::reference_internal;
  py::class_<Detected_loop>(m, "Detected_loop",
                            "A loop the detection reports: a hole (surface, physical or "
                            "unknown) or an outer border of the scan (outer).")
      .def_property_readonly(
          "type", [](const Detected_loop& loop) { return to_string(loop.type); },
          "\"surface\", \"physical\", \"unknown\" or \"outer\" (a border around data, not a "
          "hole), as in loops.txt.")
      .def_property_readonly("is_hole", &Detected_loop::is_hole, "type is not \"outer\".")
      .def_property_readonly(
          "vertices",
          [](py::object self) {
            return read_only_view(self.cast<const Detected_loop&>().boundary().vertices, self);
          },
          "uint32 array of the reported boundary's point ids in loop order: the loop's line "
          "of loops.txt.")
      .def_property_readonly(
          "metrics", [](const Detected_loop& loop) { return &loop.boundary().metrics; },
          "Loop_metrics of the reported boundary.", internal)
      .def_property_readonly(
          "centre",
          [](py::object self) {
            return read_only_view(self.cast<const Detected_loop&>().boundary().metrics.centre,
                                  self);
          },
          "(3,) the middle of the hole: metrics.centre.")
      .def_readonly("classification", &Detected_loop::classification,
                    "Hole_classification of the reported boundary (dot array, chains).")
      .def_property_readonly("minimal", boundary_of(&Detected_loop::minimal),
                             "Loop_boundary: the minimal 1-cycle, or None when the topology "
                             "does not see the loop.",
                             internal)
      .def_property_readonly("search", boundary_of(&Detected_loop::search),
                             "Loop_boundary: the boundary-graph loop (breadth-first search), "
                             "or None when the features do not see the loop.",
                             internal)
      .def_property_readonly("constricted", boundary_of(&Detected_loop::constricted),
                             "Loop_boundary: the minimal 1-cycle's constriction, or None.",
                             internal)
      .def_property_readonly(
          "chosen", [](const Detected_loop& loop) { return to_string(loop.chosen); },
          "Which boundary is reported: \"minimal\", \"search\" or \"constricted\".")
      .def_property_readonly(
          "boundary", [](const Detected_loop& loop) { return &loop.boundary(); },
          "The reported Loop_boundary (the chosen one).", internal)
      .def_readonly("rimless", &Detected_loop::rimless,
                    "A hole with no rim in the cloud (a fully sampled handle): its vertices run "
                    "over the surface around it and are not boundary points.")
      .def("__repr__", &loop_repr);

  const auto detection_of = [](py::object self) -> const Detection& {
    return self.cast<const Python_detection&>().detection;
  };
  py::class_<Python_detection>(m, "Detection", "What holes3d.detect found, and with what.")
      .def_property_readonly(
          "loops",
          [](const Python_detection& result) -> const std::vector<Detected_loop>& {
            return result.detection.loops;
          },
          "List of Detected_loop: every loop, holes and outer borders, in the order of "
          "loops.txt (by smallest vertex of the reported boundary).",
          internal)
      .def_property_readonly("holes", &hole_list,
                             "The loops that are holes (not outer borders): loops filtered by "
                             "is_hole.")
      .def_property_readonly(
          "boundary_points",
          [detection_of](py::object self) {
            return read_only_view(detection_of(self).per_point.boundary_points, self);
          },
          "uint32 array of the boundary points, ascending (boundary.txt): the reported "
          "boundaries' vertices (rimless holes excepted), the search boundaries, the open "
          "chains and the rim band around them.")
      .def_property_readonly(
          "probabilities",
          [](py::object self) {
            return read_only_view(self.cast<const Python_detection&>().probabilities, self);
          },
          "float64 array (n,): the boundary probability Pi of each point.")
      .def_property_readonly(
          "candidates",
          [detection_of](py::object self) {
            return read_only_view(detection_of(self).per_point.candidates.ids, self);
          },
          "uint32 array, ascending: the points the probabilities single out (Pi and both "
          "max-angle neighbours' Pi above the threshold), the boundary graph's vertices.")
      .def_property_readonly(
          "loop_of_point",
          [detection_of](py::object self) {
            return read_only_view(detection_of(self).per_point.loop_of_point, self);
          },
          "int32 array (n,): the index in loops of the loop whose reported boundary holds "
          "the point, or -1.")
      .def_property_readonly(
          "open_chains",
          [detection_of](py::object self) {
            return chain_views(detection_of(self).open_chains, self);
          },
          "List of uint32 arrays: boundary chains that close no loop (their points are "
          "boundary points).")
      .def_property_readonly(
          "open_outer_borders",
          [detection_of](py::object self) {
            return chain_views(detection_of(self).open_outer_borders, self);
          },
          "List of uint32 arrays: the open chains that are outer borders no loop closes (a "
          "scan's silhouette broken along a grazing stretch), the lines after the loops in "
          "loops.txt (type outer).")
      .def_property_readonly(
          "normals",
          [detection_of](py::object self) {
            return read_only_view(detection_of(self).per_point.normals, self);
          },
          "float64 array (n, 3): the normals used, the caller's or the estimated ones.")
      .def_property_readonly(
          "user_normals", [](const Python_detection& r) { return r.detection.user_normals; },
          "Whether the normals came from the caller.")
      .def_property_readonly(
          "betti_0",
          [](const Python_detection& r) { return optional_size(r.detection.diagnostics.betti_0); },
          "Betti number b0 (connected components) of the Rips complex at epsilon; None for "
          "method \"feature\". Alias: beta0.")
      .def_property_readonly(
          "betti_1",
          [](const Python_detection& r) { return optional_size(r.detection.diagnostics.betti_1); },
          "Betti number b1 (independent 1-cycles) at epsilon; None for method \"feature\". "
          "Alias: beta1.")
      .def_property_readonly(
          "average_spacing",
          [](const Python_detection& r) { return r.detection.diagnostics.scale.average_spacing; },
          "The average spacing: mean distance to the 6 nearest neighbours.")
      .def_property_readonly(
          "epsilon",
          [](const Python_detection& r) { return r.detection.diagnostics.scale.epsilon; },
          "The radius used (radius=, or 2.5 x average_spacing).")
      .def_property_readonly(
          "k", [](const Python_detection& r) { return r.detection.diagnostics.scale.k; },
          "The neighbour count used.")
      .def_property_readonly(
          "sampling_irregularity",
          [](const Python_detection& r) { return r.detection.diagnostics.sampling_irregularity; },
          "Coefficient of variation of the nearest-neighbour distances (about 0.5 for random "
          "sampling, 0.15 for a mesh's vertices).")
      .def_property_readonly(
          "graph_edges",
          [](const Python_detection& r) { return r.detection.diagnostics.graph_edges; },
          "Edges of the neighbourhood graph.")
      .def_property_readonly(
          "boundary_graph_edges",
          [](const Python_detection& r) { return r.detection.diagnostics.boundary_graph_edges; },
          "Edges of the boundary graph.")
      .def_property_readonly(
          "options", [](const Python_detection& r) { return options_dict(r.detection.options); },
          "Dict of every option used (the keys of report.json's \"options\"), with the radius "
          "and k the data gave. Alias: parameters.")
      .def_property_readonly(
          "warnings", [](const Python_detection& r) { return r.detection.diagnostics.warnings; },
          "List of sentences: isolated points, a cloud in several pieces, borders that close "
          "no loop, open or unclassified holes.")
      .def_property_readonly(
          "seconds",
          [](const Python_detection& r) {
            return seconds_dict(r.detection.diagnostics.seconds, r.seconds);
          },
          "Dict of seconds per stage, in run order, and \"total\": the whole call.")
      .def_property_readonly(
          "beta0", [](py::object self) { return self.attr("betti_0"); },
          "The Betti number b0 (issue 14's name; report.json and the C++ library say betti_0).")
      .def_property_readonly(
          "beta1", [](py::object self) { return self.attr("betti_1"); },
          "The Betti number b1 (issue 14's name; report.json and the C++ library say betti_1).")
      .def_property_readonly(
          "parameters", [](py::object self) { return self.attr("options"); },
          "The options dict (issue 14's name; report.json says options).")
      .def("__repr__", &detection_repr);

  std::string doc = detect_doc;
  const Detection_options defaults; // the keywords' defaults are the command line's
  describe_fields(m.attr("Detection"), "Detection", doc);
  describe_fields(m.attr("Detected_loop"), "Detected_loop (each of loops and holes)", doc);
  describe_fields(m.attr("Loop_boundary"), "Loop_boundary", doc);
  describe_fields(m.attr("Loop_metrics"), "Loop_metrics", doc);
  describe_fields(m.attr("Hole_classification"), "Hole_classification", doc);
  describe_fields(m.attr("Dot_chain"), "Dot_chain", doc);
  m.def("detect", &run_detect, doc.c_str(), py::arg("points"), py::arg("normals") = py::none(),
        py::kw_only(), py::arg("radius") = py::none(), py::arg("k") = py::none(),
        py::arg("threshold") = py::none(), py::arg("method") = choice_name(defaults.method),
        py::arg("boundary") = choice_name(defaults.boundary),
        py::arg("surface_rule") = choice_name(defaults.hole_classification.surface_rule),
        py::arg("hole_plane") = choice_name(defaults.hole_plane),
        py::arg("rim_normals") = choice_name(defaults.rim_normals),
        py::arg("patch_rule") = choice_name(defaults.patch_rule),
        py::arg("chain_rule") = choice_name(defaults.chain_rule),
        py::arg("notch_fraction") = py::none(), py::arg("rim_band_factor") = py::none(),
        py::arg("structured_sampling_irregularity") = py::none(),
        py::arg("structured_link_threshold") = py::none(), py::arg("threads") = py::none(),
        py::arg("progress") = py::none());
}

} // namespace holes3d::python
