// The Python module holes3d over the compiled core (no second implementation): detect, betti,
// read_point_cloud and evaluate.
#include "bindings.h"

#include <holes3d/io/read_point_cloud.h>

#ifndef HOLES3D_VERSION
#define HOLES3D_VERSION "unknown"
#endif

PYBIND11_MODULE(holes3d, m)
{
  using namespace holes3d::python;
  m.doc() = R"doc(holes3d: the boundaries of holes in 3D point clouds, each hole a surface hole (an
opening in a one-layer surface, mostly missing scan data) or a physical hole (a through-hole
surrounded by surface: a drilled hole, a donut's hole, a mug's handle).

  detect(points, normals=None, *, radius=None, k=None, ...) -> Detection
  betti(points, radius=None, k=None) -> Betti_numbers
  read_point_cloud(path) -> (points, normals or None)
  evaluate(ground_truth, detected, *, cloud=None, ...) -> dict

The C++ core of the command-line tool `holes3d`, with its defaults: the same cloud gives the
same results. Points are NumPy arrays (n, 3) of float64 or float32; the arrays inside results
are read-only views of them (no copies). Bad input raises ValueError (InputError for files)
with the message the command line prints. Names follow the C++ library (betti_0, loops,
options); the aliases beta0, beta1 and parameters are kept for the names of issue 14.)doc";
  m.attr("__version__") = HOLES3D_VERSION;
  py::register_exception<holes3d::Input_error>(m, "InputError", PyExc_ValueError);
  bind_detection(m);
  bind_topology(m);
  bind_io(m);
  bind_evaluation(m);
}
