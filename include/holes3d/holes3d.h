// Every public header of holes3d: the CGAL-style entry points and the compiled core.
#ifndef HOLES3D_HOLES3D_H
#define HOLES3D_HOLES3D_H

#include <holes3d/build_neighborhood.h>
#include <holes3d/build_rips_complex_2.h>
#include <holes3d/compute_topology.h>
#include <holes3d/core/boundary_graph.h>
#include <holes3d/core/loop_extraction.h>
#include <holes3d/core/spacing.h>
#include <holes3d/detect_holes.h>
#include <holes3d/estimate_boundary_probabilities.h>
#include <holes3d/extract_topological_boundaries.h>
#include <holes3d/loop_geometry.h>
#include <holes3d/parameters.h>

#endif // HOLES3D_HOLES3D_H
