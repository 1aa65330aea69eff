// The files view.html is made of, embedded at build time (cmake/embed_files.cmake): three.js
// r111 and the examples it needs, from Debian's libjs-three, and the page's own template and
// script (src/cli/view/).
#ifndef HOLES3D_CLI_VIEW_ASSETS_H
#define HOLES3D_CLI_VIEW_ASSETS_H

#include <array>
#include <string_view>

namespace holes3d::cli::view_assets {

extern const std::string_view three_js;
extern const std::string_view orbit_controls_js;
extern const std::string_view line_segments_geometry_js;
extern const std::string_view line_geometry_js;
extern const std::string_view line_material_js;
extern const std::string_view line_segments2_js;
extern const std::string_view line2_js;
/// view.html with the placeholders the writer fills in.
extern const std::string_view page_template;
extern const std::string_view page_js;

/// The libraries in the order they must run.
inline std::array<std::string_view, 7> libraries()
{
  return {three_js,         orbit_controls_js, line_segments_geometry_js,
          line_geometry_js, line_material_js,  line_segments2_js,
          line2_js};
}

} // namespace holes3d::cli::view_assets

#endif // HOLES3D_CLI_VIEW_ASSETS_H
