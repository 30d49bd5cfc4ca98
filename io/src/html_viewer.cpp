/// The self-contained HTML viewer page (io/html_viewer.h): three.js, the viewer's script and
/// style and three.js's licence notice are embedded into io at build time (io/CMakeLists.txt,
/// viewer_files.h); the scene is the GLB of mesh_write.cpp in base64.

#include <poinsot/geometry/error.h>
#include <poinsot/geometry/primitive_mesh.h>
#include <poinsot/io/atomic_file.h>
#include <poinsot/io/html_viewer.h>
#include <poinsot/io/svg.h>  // xml_escape

#include "scene_gltf.h"
#include "viewer_files.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>

namespace poinsot {
namespace {

/// the embedded file of stem `name`, or nothing
const Embedded_file* viewer_file(std::string_view name) {
  for (const Embedded_file& file : viewer_files())
    if (file.name == name) return &file;
  return nullptr;
}

const std::string_view missing_three_js =
    "this poinsot was built without three.js (Debian package libjs-three, /usr/share/javascript/three): "
    "install it (scripts/install-deps.sh) and rebuild to write HTML pages";

std::string number_text(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%.6g", value);
  return text;
}

std::string colour_css(const Colour& colour) {
  char text[16];
  auto channel = [](double c) { return static_cast<int>(std::lround(255.0 * std::clamp(c, 0.0, 1.0))); };
  std::snprintf(text, sizeof text, "#%02x%02x%02x", channel(colour[0]), channel(colour[1]), channel(colour[2]));
  return text;
}

/// an embedded script, checked to hold no "</script" (which would end the element early)
std::string script_element(std::string_view text, std::string_view what) {
  std::string lower(text);
  std::transform(lower.begin(), lower.end(), lower.begin(), [](unsigned char c) { return std::tolower(c); });
  if (lower.find("</script") != std::string::npos)
    throw Error(std::string("HTML viewer: the embedded ") + std::string(what) + " holds \"</script\"");
  return "<script>\n" + std::string(text) + "\n</script>\n";
}

void check_finite(const Viewer_part& part) {
  for (const Vector3& v : part.mesh.vertices)
    if (!v.allFinite()) throw Error("HTML viewer: part '" + part.name + "' has a coordinate that is not finite");
}

/// The GLB of every non-empty part (scene parts "s<i>", result k's parts "r<k>_<j>") and the
/// page data telling the script which node is which.
struct Scene_data {
  std::string glb;
  nlohmann::json parts = nlohmann::json::array();
  nlohmann::json results = nlohmann::json::array();
  std::size_t triangles = 0;
};

Scene_data scene_data(const Viewer_page& page) {
  Scene_data data;
  std::vector<Scene_part> parts;
  auto add = [&](const Viewer_part& part, const std::string& node) {
    check_finite(part);
    if (part.mesh.triangles.empty()) return false;
    parts.push_back({node, part.colour, part.mesh});
    data.parts.push_back({{"node", node}, {"name", part.name}, {"opacity", std::clamp(part.opacity, 0.05, 1.0)}});
    data.triangles += part.mesh.triangles.size();
    return true;
  };
  for (std::size_t i = 0; i < page.scene.size(); ++i) add(page.scene[i], "s" + std::to_string(i));
  for (std::size_t k = 0; k < page.results.size(); ++k) {
    nlohmann::json nodes = nlohmann::json::array();
    for (std::size_t j = 0; j < page.results[k].parts.size(); ++j) {
      const std::string node = "r" + std::to_string(k) + "_" + std::to_string(j);
      if (add(page.results[k].parts[j], node)) nodes.push_back(node);
    }
    data.results.push_back(nodes);
  }
  data.glb = scene_glb_bytes(parts);
  return data;
}

/// the results table: plain HTML (readable without scripts); `data-value` is what sorting compares
std::string results_table(const Viewer_page& page) {
  std::string html = "<table id=\"results\" data-rows=\"" + std::to_string(page.results.size()) +
                     "\">\n<thead><tr><th>#</th><th class=\"label\">result</th><th class=\"verdict\">verdict</th>";
  for (const std::string& column : page.columns) html += "<th>" + xml_escape(column) + "</th>";
  html += "</tr></thead>\n<tbody>\n";
  for (std::size_t k = 0; k < page.results.size(); ++k) {
    const Viewer_result& result = page.results[k];
    if (result.values.size() != page.columns.size())
      throw Error("HTML viewer: result '" + result.label + "' has " + std::to_string(result.values.size()) +
                  " values for " + std::to_string(page.columns.size()) + " columns");
    html += "<tr data-result=\"" + std::to_string(k) + "\"><td data-value=\"" + std::to_string(k + 1) + "\">" +
            std::to_string(k + 1) + "</td><td class=\"label\" data-value=\"" + xml_escape(result.label) + "\">" +
            xml_escape(result.label) + "</td><td class=\"verdict " + (result.good ? "good" : "bad") +
            "\" data-value=\"" + xml_escape(result.verdict) + "\">" + xml_escape(result.verdict) + "</td>";
    for (const std::optional<double>& value : result.values) {
      if (value && std::isfinite(*value))
        html += "<td data-value=\"" + number_text(*value) + "\">" + number_text(*value) + "</td>";
      else
        html += "<td data-value=\"\">&ndash;</td>";
    }
    html += "</tr>\n";
  }
  return html + "</tbody>\n</table>\n";
}

/// the text shown instead of the 3D view without WebGL: what the scene holds
std::string fallback_text(const Viewer_page& page) {
  std::string html =
      "<div id=\"fallback\" hidden><h2>WebGL is not available</h2><p>This browser cannot draw the 3D view "
      "(WebGL is off or unsupported). The results are listed on the right; the same scene opens in any glTF "
      "viewer when the command is run with <code>--out scene.glb</code>. The scene holds:</p><ul>";
  for (const Viewer_part& part : page.scene)
    html += "<li>" + xml_escape(part.name) + ": " + std::to_string(part.mesh.triangles.size()) + " triangles</li>";
  for (const Viewer_result& result : page.results) {
    html += "<li>" + xml_escape(result.label) + " (" + xml_escape(result.verdict) + "):";
    for (const Viewer_part& part : result.parts) html += " " + xml_escape(part.name) + ";";
    html += "</li>";
  }
  return html + "</ul></div>\n";
}

}  // namespace

bool html_viewer_available() {
  return viewer_file("three") && viewer_file("GLTFLoader") && viewer_file("OrbitControls") && viewer_file("copyright");
}

void check_html_path(const std::string& path) {
  std::string extension = std::filesystem::path(path).extension().string();
  std::transform(extension.begin(), extension.end(), extension.begin(),
                 [](unsigned char c) { return std::tolower(c); });
  if (extension != ".html" && extension != ".htm") throw Error(path + ": an HTML page must end in .html or .htm");
  if (!html_viewer_available()) throw Error(path + ": " + std::string(missing_three_js));
  check_output_path(path);
}

std::string viewer_html(const Viewer_page& page) {
  if (!html_viewer_available()) throw Error(std::string(missing_three_js));
  const Scene_data scene = scene_data(page);
  std::string data =
      nlohmann::json{{"glb", scene_base64(scene.glb)}, {"parts", scene.parts}, {"results", scene.results}}.dump();
  // inside <script>: no "<" at all, so nothing can end the element ("\u003c" is the same JSON)
  std::string safe_data;
  safe_data.reserve(data.size());
  for (char c : data) safe_data += c == '<' ? std::string("\\u003c") : std::string(1, c);

  std::string html = "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>" +
                     xml_escape(page.title) + "</title>\n<style>\n" + std::string(viewer_file("viewer_style")->text) +
                     "</style>\n</head>\n<body data-state=\"loading\">\n";
  html += script_element(viewer_file("viewer_errors")->text, "error script");
  html += "<div id=\"view\"><canvas id=\"canvas\"></canvas>" + fallback_text(page) +
          "<div id=\"hint\">drag: orbit &middot; wheel: zoom &middot; right-drag: pan</div></div>\n";
  html +=
      "<aside id=\"panel\">\n<h1>" + xml_escape(page.title) + "</h1>\n<ul id=\"errors\" class=\"bad\" hidden></ul>\n";
  for (const std::string& note : page.notes) html += "<p class=\"note\">" + xml_escape(note) + "</p>\n";
  html += "<p class=\"note\">Meshes are shown in full, never decimated: " + std::to_string(scene.triangles) +
          " triangles in all.</p>\n";
  if (!page.legend.empty()) {
    html += "<p class=\"legend\">";
    for (const Viewer_legend& entry : page.legend)
      html += "<span><i class=\"swatch\" style=\"background:" + colour_css(entry.colour) + "\"></i>" +
              xml_escape(entry.label) + "</span>";
    html += "</p>\n";
  }
  html +=
      "<p class=\"note\">Click a row to show that result alone; click a heading to sort.</p>\n"
      "<button id=\"show-all\" type=\"button\">Show all results</button>\n";
  html += results_table(page);
  html +=
      "<footer>Drawn with three.js r111 (Debian libjs-three), embedded in this page; its licence:\n"
      "<details><summary>three.js copyright and licence (MIT/Expat)</summary><pre>" +
      xml_escape(viewer_file("copyright")->text) + "</pre></details>\nWritten by poinsot.</footer>\n</aside>\n";
  html += "<script type=\"application/json\" id=\"poinsot-data\">" + safe_data + "</script>\n";
  html +=
      "<!-- three.js r111, Copyright 2010-2017 three.js authors, MIT licence (the notice is in the page footer) -->\n";
  html += script_element(viewer_file("three")->text, "three.min.js");
  html += script_element(viewer_file("GLTFLoader")->text, "GLTFLoader.js");
  html += script_element(viewer_file("OrbitControls")->text, "OrbitControls.js");
  html += script_element(viewer_file("viewer_script")->text, "viewer script");
  html += "</body>\n</html>\n";
  return html;
}

void write_viewer_html(const std::string& path, const Viewer_page& page) {
  check_html_path(path);
  write_file_atomically(path, viewer_html(page));
}

std::vector<Viewer_part> contact_viewer_parts(std::span<const Contact_3> contacts, const Triangle_mesh& reference,
                                              const Marker_options& options, const Colour& colour,
                                              const std::string& where) {
  // the sizes of contact_markers (mesh_write.cpp)
  const double diagonal = std::max(bounding_box(reference).diagonal(), 1e-12);
  const double radius = options.marker_radius > 0.0 ? options.marker_radius : 0.015 * diagonal;
  const double height = options.cone_height > 0.0 ? options.cone_height : 0.08 * diagonal;
  const int segments = std::max(options.cone_segments, 3);
  Viewer_part points{where + " contacts", colour, {}, 1.0}, cones{where + " friction cones", colour, {}, 0.4};
  for (std::size_t c = 0; c < contacts.size(); ++c) {
    const Contact_3& contact = contacts[c];
    validate_contact(contact, where + " contact " + std::to_string(c));
    append_mesh(points.mesh, icosphere(1, radius, contact.point));
    const Vector3 outward = -contact.normal.normalized();
    const double base = contact.mu > 0.0 ? height * contact.mu : 0.15 * radius;
    append_mesh(cones.mesh, friction_cone_mesh(contact.point, outward, height, base, segments));
  }
  return {points, cones};
}

}  // namespace poinsot
