#include "scene_plan.h"

#include <cstdio>
#include <utility>

namespace holes3d::tools::scenes {

Hole_plan circle_hole(Loop_type type, std::string shape, const Vector_3& center,
                      const Vector_3& axis, double radius)
{
  Hole_plan plan;
  plan.hole.type = type;
  plan.hole.accept_types = {type};
  plan.hole.shape = std::move(shape);
  plan.hole.center = center;
  plan.hole.axis = normalized(axis);
  plan.hole.radius = radius;
  const Vector_3 unit_axis = plan.hole.axis;
  plan.curve = [=](double step) { return circle_curve(center, unit_axis, radius, step); };
  return plan;
}

Hole_plan outer_border(std::string shape, const Vector_3& axis,
                       std::function<Point_coordinates(double)> curve)
{
  Hole_plan plan;
  plan.hole.type = Loop_type::outer;
  plan.hole.accept_types = {Loop_type::outer};
  plan.hole.shape = std::move(shape);
  plan.hole.axis = normalized(axis);
  plan.curve = std::move(curve);
  plan.center_from_rim = true;
  return plan;
}

Hole_plan axis_only_hole(std::string shape, const Vector_3& center, const Vector_3& axis,
                         double radius, double max_radius, double max_axial, std::string note)
{
  Hole_plan plan;
  plan.hole.type = Loop_type::physical;
  plan.hole.accept_types = {Loop_type::physical};
  plan.hole.shape = std::move(shape);
  plan.hole.center = center;
  plan.hole.axis = normalized(axis);
  plan.hole.radius = radius;
  plan.hole.rim_role = Rim_role::none;
  plan.hole.match_by_rim = false;
  plan.hole.match_by_winding = Winding_match{center, plan.hole.axis, max_radius, max_axial};
  plan.hole.note = std::move(note);
  plan.curve = [](double) { return Point_coordinates(); };
  return plan;
}

std::string number_text(double value)
{
  char text[32];
  std::snprintf(text, sizeof text, "%g", value);
  return text;
}

} // namespace holes3d::tools::scenes
