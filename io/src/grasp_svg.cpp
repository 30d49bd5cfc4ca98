#include <poinsot/io/grasp_svg.h>

#include <poinsot/geometry/friction_cone.h>
#include <poinsot/geometry/number_text.h>
#include <poinsot/geometry/wrench_axis.h>
#include <poinsot/io/svg.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <variant>

namespace poinsot {
namespace {

const char* const object_colour = "#333333";
const char* const cone_colour = "#1f77b4";
const char* const fc_colour = "#2ca02c";
const char* const not_fc_colour = "#ff7f0e";
const char* const unresisted_colour = "#d62728";

/// returns the convex hull of `points`, counter-clockwise (Andrew's monotone chain, floating
/// point: for the picture only, the verdict is decided exactly elsewhere).
std::vector<Vector2> convex_hull(std::vector<Vector2> points) {
  std::sort(points.begin(), points.end(),
            [](const Vector2& a, const Vector2& b) { return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y()); });
  points.erase(std::unique(points.begin(), points.end()), points.end());
  if (points.size() < 3) return points;
  std::vector<Vector2> hull(2 * points.size());
  std::size_t k = 0;
  for (std::size_t i = 0; i < points.size(); ++i) {
    while (k >= 2 && cross(hull[k - 1] - hull[k - 2], points[i] - hull[k - 2]) <= 0.0) --k;
    hull[k++] = points[i];
  }
  for (std::size_t i = points.size() - 1, lower = k + 1; i-- > 0;) {
    while (k >= lower && cross(hull[k - 1] - hull[k - 2], points[i] - hull[k - 2]) <= 0.0) --k;
    hull[k++] = points[i];
  }
  hull.resize(k - 1);
  return hull;
}

/// clips the line through `point` along `direction` to `box`; false if it misses.
bool clip_line(const Vector2& point, const Vector2& direction, const Bounding_box_2& box, Vector2& a, Vector2& b) {
  double low = -std::numeric_limits<double>::infinity(), high = std::numeric_limits<double>::infinity();
  for (int axis = 0; axis < 2; ++axis) {
    if (direction[axis] == 0.0) {
      if (point[axis] < box.min[axis] || point[axis] > box.max[axis]) return false;
      continue;
    }
    double t0 = (box.min[axis] - point[axis]) / direction[axis];
    double t1 = (box.max[axis] - point[axis]) / direction[axis];
    if (t0 > t1) std::swap(t0, t1);
    low = std::max(low, t0);
    high = std::min(high, t1);
  }
  if (!(low < high)) return false;
  a = point + low * direction;
  b = point + high * direction;
  return true;
}

std::string verdict_caption(const Verdict& verdict) {
  std::string caption;
  switch (verdict.closure) {
    case Closure::force_closure: caption = "FORCE CLOSURE"; break;
    case Closure::marginal: caption = "NOT force closure (marginal equilibrium)"; break;
    case Closure::not_in_equilibrium: caption = "NOT force closure (not in equilibrium)"; break;
  }
  caption += std::string(" - ") + std::string(method_name(verdict.method)) + (verdict.exact ? " test, exact" : " test");
  if (verdict.quality.q_g) caption += ", Q_G = " + short_number(*verdict.quality.q_g);
  return caption;
}

}  // namespace

std::string grasp_svg(const Grasp_2& grasp, const Polygon_2* object, const Geometric_result& result,
                      const Grasp_svg_options& options) {
  const Verdict& verdict = result.verdict;
  const Vector2 o = grasp.origin;

  // The picture's extent: the object (or the contacts) and o.
  Bounding_box_2 part;
  if (object) part.extend(std::span<const Vector2>(object->vertices()));
  for (const Contact_2& contact : grasp.contacts) part.extend(contact.point);
  part.extend(o);
  const double extent = part.empty() ? 1.0 : std::max({part.max.x() - part.min.x(), part.max.y() - part.min.y(), 1e-9});
  const double unit_force = options.force_scale > 0.0 ? options.force_scale : extent / 8.0;
  const double cone_length = 0.14 * extent;

  Bounding_box_2 box = part;
  box.extend(o, 2.0 * unit_force);
  for (const Contact_2& contact : grasp.contacts) box.extend(contact.point, 0.05 * extent);
  std::optional<Planar_push> push;
  const auto* certificate = std::get_if<Planar_force_certificate>(&verdict.certificate);
  if (!verdict.force_closure() && certificate && certificate->unresisted_wrench) {
    push = planar_push(*certificate->unresisted_wrench, o);
    // A push whose line lies far away would shrink the picture: keep the point if near.
    if (!push->pure_torque && (push->point - o).norm() < 2.0 * extent) box.extend(push->point, 0.1 * extent);
  }
  // Room around the part for the lines of action.
  Bounding_box_2 frame = box;
  frame.extend(box.min - Vector2::Constant(0.08 * extent));
  frame.extend(box.max + Vector2::Constant(0.08 * extent));

  Svg_canvas svg(frame, options.width, 56.0);
  svg.set_title(options.title.empty() ? "poinsot grasp" : options.title);

  if (object) {
    svg.begin_group("object", "object outline");
    svg.polygon(object->vertices(), stroked(object_colour, 1.5).with_fill("#eeeeee"));
    svg.end_group();
  }

  // Cone edges in contact order, as the geometric test numbers them.
  std::vector<std::pair<Vector2, Vector2>> edges;  // (point, unit direction)
  for (const Contact_2& contact : grasp.contacts) {
    const Cone_edges_2 cone = unit_cone_edges(contact);
    for (int j = 0; j < cone.count; ++j) edges.emplace_back(contact.point, cone.edges[static_cast<std::size_t>(j)]);
  }

  if (options.show_lines_of_action) {
    svg.begin_group("lines-of-action", "lines of action of the cone edges");
    for (const auto& [point, direction] : edges) {
      Vector2 a, b;
      if (clip_line(point, direction, frame, a, b))
        svg.line(a, b, stroked("#888888", 0.6).with_opacity(0.6).with_dash("3 3"));
    }
    svg.end_group();
  }

  svg.begin_group("contacts", "contacts and friction cones");
  for (std::size_t i = 0; i < grasp.contacts.size(); ++i) {
    const Contact_2& contact = grasp.contacts[i];
    const Cone_edges_2 cone = unit_cone_edges(contact);
    const Vector2 normal = contact.normal.normalized();
    if (cone.count == 2) {
      const std::vector<Vector2> wedge = {contact.point, contact.point + cone_length * cone.edges[0],
                                          contact.point + cone_length * cone.edges[1]};
      svg.polygon(wedge, filled(cone_colour, 0.35));
    }
    svg.arrow(contact.point, contact.point + cone_length * normal, stroked(cone_colour, 1.5), 8.0);
    svg.marker(contact.point, 4.0, stroked("white", 1.0).with_fill(cone_colour));
    const Vector2 label_offset = -18.0 * Vector2(normal.x(), -normal.y());  // outside the object, pixels (y down)
    svg.text(contact.point, std::to_string(i), text_style(12.0, cone_colour, "middle"),
             label_offset + Vector2(0.0, 4.0));
  }
  svg.end_group();

  // Forces through o and the convex polygon of their tips.
  const char* const force_colour = verdict.force_closure() ? fc_colour : not_fc_colour;
  // (The deciding forces, and for FC the vertices of Q_G's polygon: the other forces through
  // o, one per pair of cone edges, lie inside it and are not listed.)
  svg.begin_group("forces-through-o", "deciding forces through o (Step II) and the convex polygon of the tips");
  svg.circle(o, 2.0 * unit_force, stroked("#aaaaaa", 0.8).with_dash("5 4"));
  std::vector<Vector2> tips;
  for (const auto* list : {&result.forces, &result.polygon})
    for (const Force_through_origin& force : *list) tips.push_back(o + unit_force * force.force);
  const std::vector<Vector2> hull = convex_hull(tips);
  if (hull.size() >= 3) {
    svg.polygon(hull, filled(force_colour, 0.25));
  } else if (hull.size() == 2) {
    svg.line(hull[0], hull[1], stroked(force_colour, 1.0).with_opacity(0.5));
  }
  for (const Vector2& tip : tips) svg.arrow(o, tip, stroked(force_colour, 2.0), 9.0);
  svg.end_group();

  svg.begin_group("origin", "reference point o");
  svg.marker(o, 3.5, filled("black"));
  svg.text(o, "o", text_style(13.0), Vector2(6.0, -6.0));
  svg.end_group();

  std::string certificate_text;
  if (verdict.force_closure()) {
    certificate_text = std::to_string(result.forces.size()) + " forces through o positively span the plane: o is inside their polygon";
  } else if (push) {
    certificate_text = describe_unresisted(*push);
    svg.begin_group("unresisted", certificate_text);
    const Svg_style style = stroked(unresisted_colour, 2.5);
    if (push->pure_torque) {
      const double radius = 1.3 * unit_force;
      const double sense = push->torque >= 0.0 ? 1.0 : -1.0;
      std::vector<Vector2> arc;
      const int steps = 40;
      for (int k = 0; k <= steps; ++k) {
        const double angle = sense * (0.25 + 1.4 * k / steps) * std::numbers::pi;
        arc.push_back(o + radius * Vector2(std::cos(angle), std::sin(angle)));
      }
      svg.polyline(arc, style);
      const Vector2 end = arc.back(), before = arc[arc.size() - 2];
      svg.arrow(before, end + (end - before) * 0.5, style, 12.0);
    } else {
      Vector2 a, b;
      if (clip_line(push->point, push->direction, frame, a, b))
        svg.line(a, b, stroked(unresisted_colour, 1.0).with_opacity(0.7).with_dash("6 4"));
      const double length = 2.0 * unit_force;
      svg.arrow(push->point - length * push->direction, push->point, style, 13.0);
      svg.marker(push->point, 3.0, filled(unresisted_colour));
    }
    svg.end_group();
  } else {
    certificate_text = "no forces through o span the plane";
  }

  svg.begin_group("caption");
  double y = 18.0;
  if (!options.title.empty()) {
    // About 0.55 em per character in a sans-serif font: cut what would run off the picture.
    const std::size_t fits = static_cast<std::size_t>(std::max(10.0, (options.width - 20.0) / (0.55 * 13.0)));
    std::string title = options.title;
    if (title.size() > fits) title = title.substr(0, fits - 3) + "...";
    svg.text_at_pixels(Vector2(10.0, y), title, text_style(13.0));
    y += 16.0;
  }
  svg.text_at_pixels(Vector2(10.0, y), verdict_caption(verdict),
                     text_style(14.0, verdict.force_closure() ? fc_colour : unresisted_colour));
  y += 16.0;
  svg.text_at_pixels(Vector2(10.0, std::min(y, 56.0)), certificate_text, text_style(12.0, "#444444"));
  svg.end_group();
  return svg.str();
}

}  // namespace poinsot
