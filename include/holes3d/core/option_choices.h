// The choices of the detection's enum options, one table per option: to_string, the command
// line's and the Python module's parsers and their help texts all read these tables, so a new
// choice is added in one place.
#ifndef HOLES3D_CORE_OPTION_CHOICES_H
#define HOLES3D_CORE_OPTION_CHOICES_H

#include <holes3d/core/detection_options.h>

#include <array>
#include <optional>
#include <string>
#include <string_view>

namespace holes3d {

/// One choice of an option: its value and its name, as the command line, the Python module and
/// report.json spell it.
template <class Enum>
struct Option_choice
{
  /// The value.
  Enum value;
  /// Its name.
  const char* name;
};

/// `Option_choices<Enum>::all` lists every value of `Enum`, the default first (the help's order).
template <class Enum>
struct Option_choices;

/// The choices of Detection_method.
template <>
struct Option_choices<Detection_method>
{
  /// Every choice.
  static constexpr std::array<Option_choice<Detection_method>, 3> all = {
      {{Detection_method::combined, "combined"},
       {Detection_method::feature, "feature"},
       {Detection_method::topological, "topological"}}};
};

/// The choices of Boundary_kind.
template <>
struct Option_choices<Boundary_kind>
{
  /// Every choice.
  static constexpr std::array<Option_choice<Boundary_kind>, 4> all = {
      {{Boundary_kind::tightest, "tightest"},
       {Boundary_kind::minimal, "minimal"},
       {Boundary_kind::search, "search"},
       {Boundary_kind::constricted, "constricted"}}};
};

/// The choices of Surface_rule.
template <>
struct Option_choices<Surface_rule>
{
  /// Every choice.
  static constexpr std::array<Option_choice<Surface_rule>, 2> all = {
      {{Surface_rule::not_physical, "not_physical"},
       {Surface_rule::parallel_chain, "parallel_chain"}}};
};

/// The choices of Hole_plane.
template <>
struct Option_choices<Hole_plane>
{
  /// Every choice.
  static constexpr std::array<Option_choice<Hole_plane>, 3> all = {
      {{Hole_plane::sight, "sight"},
       {Hole_plane::opening, "opening"},
       {Hole_plane::boundary, "boundary"}}};
};

/// The choices of Patch_rule.
template <>
struct Option_choices<Patch_rule>
{
  /// Every choice.
  static constexpr std::array<Option_choice<Patch_rule>, 2> all = {
      {{Patch_rule::facing, "facing"}, {Patch_rule::projection, "projection"}}};
};

/// The choices of Chain_rule.
template <>
struct Option_choices<Chain_rule>
{
  /// Every choice.
  static constexpr std::array<Option_choice<Chain_rule>, 2> all = {
      {{Chain_rule::chain_cover, "chain_cover"}, {Chain_rule::longest_path, "longest_path"}}};
};

/// The choices of Rim_normals.
template <>
struct Option_choices<Rim_normals>
{
  /// Every choice.
  static constexpr std::array<Option_choice<Rim_normals>, 2> all = {
      {{Rim_normals::quadric, "quadric"}, {Rim_normals::plane, "plane"}}};
};

/// The choices of Reduction.
template <>
struct Option_choices<Reduction>
{
  /// Every choice.
  static constexpr std::array<Option_choice<Reduction>, 2> all = {
      {{Reduction::optimised, "optimised"}, {Reduction::plain, "plain"}}};
};

/// The choices of Shape_kernel_width.
template <>
struct Option_choices<Shape_kernel_width>
{
  /// Every choice.
  static constexpr std::array<Option_choice<Shape_kernel_width>, 2> all = {
      {{Shape_kernel_width::plain_norm, "plain_norm"},
       {Shape_kernel_width::squared_norm, "squared_norm"}}};
};

/// The name of `value` ("?" for a value outside the enum's list).
template <class Enum>
const char* choice_name(Enum value)
{
  for (const Option_choice<Enum>& choice : Option_choices<Enum>::all)
    if (choice.value == value)
      return choice.name;
  return "?";
}

/// The value named `name`, if one is.
template <class Enum>
std::optional<Enum> choice_value(std::string_view name)
{
  for (const Option_choice<Enum>& choice : Option_choices<Enum>::all)
    if (name == choice.name)
      return choice.value;
  return std::nullopt;
}

/// Every name, joined by `separator` ("combined|feature|topological").
template <class Enum>
std::string choice_names(std::string_view separator)
{
  std::string names;
  for (const Option_choice<Enum>& choice : Option_choices<Enum>::all)
    names += (names.empty() ? "" : std::string(separator)) + choice.name;
  return names;
}

} // namespace holes3d

#endif // HOLES3D_CORE_OPTION_CHOICES_H
