/// \file fixture_pictures.cpp
/// Pictures of fixture layouts (fixture_pictures.h).

#include <poinsot/geometry/error.h>
#include <poinsot/geometry/number_text.h>
#include <poinsot/geometry/primitive_mesh.h>
#include <poinsot/io/fixture_pictures.h>
#include <poinsot/io/mesh_io.h>
#include <poinsot/io/svg.h>

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <numbers>

namespace poinsot {

namespace {

constexpr const char* locator_colour = "#1f77b4";
constexpr const char* clamp_colour = "#ff7f0e";
constexpr const char* reaction_colour = "#d62728";
constexpr const char* free_colour = "#9467bd";

/// returns the force on each contact (layout order) under load `load` of a feasible plan:
/// the clamps' preloads and the locators' reactions.
template <int D>
std::vector<double> contact_forces(const Fixture_spec<D>& spec, const Clamp_plan& plan, std::size_t load) {
  std::vector<double> forces(spec.layout.contacts.size(), 0.0);
  if (!plan.feasible || load >= plan.reactions.size()) return forces;
  std::size_t locator = 0, clamp = 0;
  for (std::size_t i = 0; i < forces.size(); ++i)
    forces[i] = spec.layout.contacts[i].role == Fixture_role::locator ? plan.reactions[load][locator++] : plan.forces[clamp++];
  return forces;
}

std::string caption(const Fixture_report& report, int dimension) {
  const Locating_analysis& a = report.analysis;
  std::string text = "rank " + std::to_string(a.rank) + (a.deterministic ? " (located)" : " (NOT located)");
  text += a.form_closure ? ", form closure" : ", NOT form closure";
  if (!a.datums.empty()) text += dimension == 2 ? ", 2-1 layout" : ", 3-2-1 layout";
  if (report.clamp.feasible && !report.clamp.forces.empty()) {
    text += ", clamps";
    for (const double force : report.clamp.forces) text += " " + short_number(force);
  } else if (!report.clamp.feasible) {
    text += ", no clamp plan";
  }
  return text;
}

}  // namespace

std::string fixture_svg(const Fixture_problem& problem, const Fixture_report& report) {
  const auto* spec = std::get_if<Fixture_spec<2>>(&problem.content);
  if (!spec) throw Error("fixture picture: an SVG draws a 2D layout");
  const Fixture_layout<2>& layout = spec->layout;
  Bounding_box_2 box;
  if (problem.polygon) box.extend(problem.polygon->vertices());
  for (const auto& c : layout.contacts) box.extend(c.point);
  box.extend(layout.origin);
  const double size = std::max((box.max - box.min).norm(), 1e-300);
  const double arrow_length = 0.12 * size;
  for (const auto& c : layout.contacts) box.extend(c.point - arrow_length * c.normal.stableNormalized());
  if (report.accuracy)
    for (const auto& e : report.accuracy->datum_points) box.extend(Vector2(e.point.x(), e.point.y()));
  Svg_canvas svg(box);
  svg.set_title(problem.name.empty() ? "fixture layout" : problem.name);
  if (problem.polygon) {
    svg.begin_group("part");
    svg.polygon(problem.polygon->vertices(), stroked("black", 1.5).with_fill("#eeeeee"));
    svg.end_group();
  }
  svg.begin_group("contacts");
  for (std::size_t i = 0; i < layout.contacts.size(); ++i) {
    const auto& c = layout.contacts[i];
    const bool locator = c.role == Fixture_role::locator;
    const Vector2 n = c.normal.stableNormalized();
    svg.arrow(c.point - arrow_length * n, c.point, stroked(locator ? locator_colour : clamp_colour, 2.5));
    svg.marker(c.point, 3.0, filled(locator ? locator_colour : clamp_colour));
    svg.text(c.point - 1.15 * arrow_length * n, (locator ? "L" : "C") + std::to_string(i),
             text_style(12.0, locator ? locator_colour : clamp_colour, "middle"), Vector2(0.0, 4.0));
  }
  svg.end_group();
  const std::vector<double> forces = contact_forces(*spec, report.clamp, 0);
  const double largest = *std::max_element(forces.begin(), forces.end());
  if (largest > 0.0) {
    svg.begin_group("reactions", report.load_names.empty() ? "" : "forces under " + report.load_names.front());
    for (std::size_t i = 0; i < forces.size(); ++i) {
      if (!(forces[i] > 0.0)) continue;
      const auto& c = layout.contacts[i];
      const Vector2 n = c.normal.stableNormalized();
      svg.arrow(c.point, c.point + 0.8 * arrow_length * forces[i] / largest * n, stroked(reaction_colour, 1.5), 8.0);
    }
    svg.end_group();
  }
  svg.begin_group("origin");
  svg.marker(layout.origin, 3.0, filled("black"));
  svg.text(layout.origin, "o", text_style(12.0), Vector2(6.0, -6.0));
  svg.end_group();
  if (!report.analysis.free_motions.empty()) {
    svg.begin_group("free_motions");
    for (const Part_motion& motion : report.analysis.free_motions) {
      if (motion.kind == Part_motion::Kind::translation) {
        svg.arrow(layout.origin, layout.origin + 1.5 * arrow_length * Vector2(motion.direction.x(), motion.direction.y()),
                  stroked(free_colour, 2.0).with_dash("5 3"));
      } else {
        const Vector2 centre(motion.point.x(), motion.point.y());
        svg.circle(centre, 0.3 * arrow_length, stroked(free_colour, 2.0).with_dash("5 3"));
        svg.text(centre, "free rotation", text_style(11.0, free_colour, "middle"), Vector2(0.0, -14.0));
      }
    }
    svg.end_group();
  }
  double magnification = 0.0;
  if (report.accuracy && report.accuracy->tolerance > 0.0 && !report.accuracy->datum_points.empty()) {
    const Locating_accuracy& accuracy = *report.accuracy;
    double worst = 0.0;
    for (const auto& e : accuracy.datum_points) worst = std::max(worst, e.worst);
    magnification = worst > 0.0 ? 0.1 * size / worst : 0.0;
    svg.begin_group("datum_errors");
    for (const auto& e : accuracy.datum_points) {
      const Vector2 p(e.point.x(), e.point.y());
      const Vector2 r = p - layout.origin;
      // M = dt + dtheta x r for each locator's unit error (the sensitivity's columns).
      Eigen::MatrixXd m(2, accuracy.sensitivity.cols());
      m.row(0) = accuracy.sensitivity.row(0) - r.y() * accuracy.sensitivity.row(2);
      m.row(1) = accuracy.sensitivity.row(1) + r.x() * accuracy.sensitivity.row(2);
      const Eigen::Matrix2d covariance = accuracy.tolerance * accuracy.tolerance * m * m.transpose();
      const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eigen(covariance);
      std::vector<Vector2> ellipse;
      for (int k = 0; k < 48; ++k) {
        const double t = 2.0 * std::numbers::pi * k / 48.0;
        const Vector2 unit(std::cos(t), std::sin(t));
        ellipse.push_back(p + magnification * eigen.eigenvectors() *
                                  (eigen.eigenvalues().cwiseMax(0.0).cwiseSqrt().array() * unit.array()).matrix());
      }
      svg.polygon(ellipse, stroked(free_colour, 1.5).with_fill(free_colour).with_opacity(0.35));
      svg.marker(p, 2.5, filled(free_colour));
      svg.text(p, "worst " + short_number(e.worst), text_style(11.0, free_colour), Vector2(8.0, 12.0));
    }
    svg.end_group();
  }
  svg.begin_group("caption");
  svg.text_at_pixels(Vector2(10.0, 18.0), problem.name.empty() ? std::string("fixture layout") : problem.name, text_style(13.0));
  svg.text_at_pixels(Vector2(10.0, 34.0), caption(report, 2), text_style(12.0, report.analysis.form_closure ? "#2ca02c" : reaction_colour));
  if (magnification > 0.0)
    svg.text_at_pixels(Vector2(10.0, 50.0), "error ellipses (1 sigma, eps = " + short_number(report.accuracy->tolerance) +
                                                ") magnified " + short_number(magnification) + "x",
                       text_style(11.0, "#444444"));
  svg.end_group();
  return svg.str();
}

namespace {

/// returns a solid arrow from `tail` to `head` (shaft radius `radius`, head 3 radii wide).
Triangle_mesh arrow_mesh(const Vector3& tail, const Vector3& head, double radius) {
  const Vector3 axis = head - tail;
  const double length = axis.norm();
  const Vector3 d = axis / length;
  const double head_length = std::min(0.4 * length, 6.0 * radius);
  Triangle_mesh arrow;
  // cylinder_mesh's axis is x, cone_mesh's z: rotate each onto d.
  const Eigen::Quaterniond to_x = Eigen::Quaterniond::FromTwoVectors(Vector3::UnitX(), d);
  const Eigen::Quaterniond to_z = Eigen::Quaterniond::FromTwoVectors(Vector3::UnitZ(), d);
  const double shaft = length - head_length;
  Transform3 shaft_pose = Transform3::Identity();
  shaft_pose.translate(tail + 0.5 * shaft * d).rotate(to_x);
  append_mesh(arrow, transformed(cylinder_mesh(radius, 0.5 * shaft, 12), shaft_pose));
  Transform3 head_pose = Transform3::Identity();
  head_pose.translate(tail + shaft * d).rotate(to_z);
  append_mesh(arrow, transformed(cone_mesh(3.0 * radius, head_length, 12), head_pose));
  return arrow;
}

Colour colour_of(const char* hex) {
  const unsigned value = static_cast<unsigned>(std::stoul(std::string(hex + 1), nullptr, 16));
  return {((value >> 16) & 255) / 255.0, ((value >> 8) & 255) / 255.0, (value & 255) / 255.0};
}

}  // namespace

std::vector<Scene_part> fixture_scene_parts(const Fixture_problem& problem, const Fixture_report& report) {
  const auto* spec = std::get_if<Fixture_spec<3>>(&problem.content);
  if (!spec) throw Error("fixture picture: a 3D scene draws a 3D layout");
  const Fixture_layout<3>& layout = spec->layout;
  double size = 0.0;
  for (const auto& a : layout.contacts)
    for (const auto& b : layout.contacts) size = std::max(size, (a.point - b.point).norm());
  if (!(size > 0.0)) size = 1.0;
  const double arrow_length = 0.15 * size, radius = 0.006 * size;
  Scene_part locators{"locators", colour_of(locator_colour), {}}, clamps{"clamps", colour_of(clamp_colour), {}};
  Scene_part reactions{"reactions", colour_of(reaction_colour), {}};
  for (const auto& c : layout.contacts) {
    const Vector3 n = c.normal.stableNormalized();
    append_mesh(c.role == Fixture_role::locator ? locators.mesh : clamps.mesh, arrow_mesh(c.point - arrow_length * n, c.point, radius));
  }
  const std::vector<double> forces = contact_forces(*spec, report.clamp, 0);
  const double largest = *std::max_element(forces.begin(), forces.end());
  for (std::size_t i = 0; i < forces.size() && largest > 0.0; ++i) {
    if (!(forces[i] > 0.0)) continue;
    const auto& c = layout.contacts[i];
    const Vector3 n = c.normal.stableNormalized();
    append_mesh(reactions.mesh, arrow_mesh(c.point, c.point + 0.8 * arrow_length * forces[i] / largest * n, 0.7 * radius));
  }
  std::vector<Scene_part> parts;
  for (Scene_part* part : {&locators, &clamps, &reactions})
    if (!part->mesh.triangles.empty()) parts.push_back(std::move(*part));
  return parts;
}

void write_fixture_scene(const std::string& path, const Fixture_problem& problem, const Fixture_report& report) {
  write_scene(path, fixture_scene_parts(problem, report));
}

}  // namespace poinsot
