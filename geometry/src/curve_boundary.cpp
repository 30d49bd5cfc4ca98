#include <poinsot/geometry/curve_boundary.h>
#include <poinsot/geometry/error.h>
#include <poinsot/geometry/polygon.h>

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>

namespace poinsot {

Curve_piece Curve_piece::segment(const Vector2& a, const Vector2& b) {
  Curve_piece piece;
  piece.kind = Kind::segment;
  piece.start = a;
  piece.end = b;
  return piece;
}

Curve_piece Curve_piece::arc(const Vector2& centre, double radius, double start_angle, double sweep) {
  Curve_piece piece;
  piece.kind = Kind::arc;
  piece.centre = centre;
  piece.radius = radius;
  piece.start_angle = start_angle;
  piece.sweep = sweep;
  return piece;
}

Vector2 Curve_piece::point_at(double t) const {
  if (kind == Kind::segment) return start + t * (end - start);
  const double angle = start_angle + t * sweep;
  return centre + radius * Vector2(std::cos(angle), std::sin(angle));
}

Vector2 Curve_piece::first_point() const { return kind == Kind::segment ? start : point_at(0.0); }
Vector2 Curve_piece::last_point() const { return kind == Kind::segment ? end : point_at(1.0); }

Vector2 Curve_piece::tangent_at(double t) const {
  if (kind == Kind::segment) return (end - start).normalized();
  const double angle = start_angle + t * sweep;
  const Vector2 radial(std::cos(angle), std::sin(angle));
  return sweep > 0.0 ? perp(radial) : Vector2(-perp(radial));
}

double Curve_piece::length() const {
  return kind == Kind::segment ? (end - start).norm() : radius * std::abs(sweep);
}

Curve_piece Curve_piece::reversed() const {
  if (kind == Kind::segment) return segment(end, start);
  return arc(centre, radius, start_angle + sweep, -sweep);
}

namespace {

std::string piece_name(std::size_t i) { return "curve piece " + std::to_string(i); }

void validate_piece(const Curve_piece& piece, std::size_t i) {
  if (piece.kind == Curve_piece::Kind::segment) {
    if (!piece.start.allFinite() || !piece.end.allFinite()) throw Error(piece_name(i) + ": segment end point is not finite");
    if (piece.start == piece.end) throw Error(piece_name(i) + ": segment has zero length");
    return;
  }
  if (!piece.centre.allFinite() || !std::isfinite(piece.radius) || !std::isfinite(piece.start_angle) ||
      !std::isfinite(piece.sweep))
    throw Error(piece_name(i) + ": arc has a value that is not finite");
  if (!(piece.radius > 0.0)) throw Error(piece_name(i) + ": arc radius must be positive");
  if (piece.sweep == 0.0) throw Error(piece_name(i) + ": arc sweeps a zero angle");
  if (std::abs(piece.sweep) > 2.0 * std::numbers::pi * (1.0 + 1e-12))
    throw Error(piece_name(i) + ": arc sweeps more than a full turn");
}

/// appends the piece's flattening (its start point, then interior points), arcs at most 2
/// degrees per chord.
void flatten(const Curve_piece& piece, std::vector<Vector2>& points) {
  points.push_back(piece.first_point());
  if (piece.kind == Curve_piece::Kind::segment) return;
  const int chords = std::max(2, static_cast<int>(std::ceil(std::abs(piece.sweep) / (2.0 * std::numbers::pi / 180.0))));
  for (int k = 1; k < chords; ++k) points.push_back(piece.point_at(static_cast<double>(k) / chords));
}

/// returns the largest distance from `point` to the piece.
double max_distance(const Curve_piece& piece, const Vector2& point) {
  double largest = std::max((piece.first_point() - point).norm(), (piece.last_point() - point).norm());
  if (piece.kind == Curve_piece::Kind::arc) {
    // The farthest point of the full circle is opposite `point`; count it if the arc has it.
    const Vector2 away = piece.centre - point;
    const double angle = away.norm() > 0.0 ? std::atan2(away.y(), away.x()) : piece.start_angle;
    const double lo = std::min(piece.start_angle, piece.start_angle + piece.sweep);
    const double offset = std::remainder(angle - lo, 2.0 * std::numbers::pi);
    const double within = offset < 0.0 ? offset + 2.0 * std::numbers::pi : offset;
    if (within <= std::abs(piece.sweep)) largest = std::max(largest, away.norm() + piece.radius);
  }
  return largest;
}

}  // namespace

Curve_boundary::Curve_boundary(std::vector<Curve_piece> pieces, const Boundary_options& options)
    : m_pieces(std::move(pieces)) {
  if (m_pieces.empty()) throw Error("curve has no pieces");
  for (std::size_t i = 0; i < m_pieces.size(); ++i) validate_piece(m_pieces[i], i);
  Eigen::AlignedBox2d box;
  for (const Curve_piece& piece : m_pieces) {
    std::vector<Vector2> points;
    flatten(piece, points);
    for (const Vector2& p : points) box.extend(p);
    box.extend(piece.last_point());
  }
  const double scale = std::max(box.sizes().maxCoeff(), 1e-300);
  for (std::size_t i = 0; i < m_pieces.size(); ++i) {
    const std::size_t next = (i + 1) % m_pieces.size();
    const double gap = (m_pieces[i].last_point() - m_pieces[next].first_point()).norm();
    if (gap > 1e-6 * scale) {
      if (next == 0)
        throw Error("curve is open: the last piece (" + std::to_string(i) + ") ends " + std::to_string(gap) +
                    " away from the start of piece 0");
      throw Error(piece_name(i) + " ends " + std::to_string(gap) + " away from the start of piece " + std::to_string(next));
    }
  }
  std::vector<Vector2> flattened;
  for (const Curve_piece& piece : m_pieces) flatten(piece, flattened);
  // Simple and counter-clockwise: exactly decided on the flattening by Polygon_2.
  try {
    const Polygon_2 check(flattened);
    m_was_reversed = check.was_reversed();
  } catch (const Error& error) {
    throw Error(std::string("curve: ") + error.what() + " (in its flattening)");
  }
  if (m_was_reversed) {
    std::vector<Curve_piece> reversed;
    reversed.reserve(m_pieces.size());
    for (auto it = m_pieces.rbegin(); it != m_pieces.rend(); ++it) reversed.push_back(it->reversed());
    m_pieces = std::move(reversed);
    flattened.clear();
    for (const Curve_piece& piece : m_pieces) flatten(piece, flattened);
  }
  m_flattened = std::move(flattened);

  // Perimeter fractions at piece starts.
  std::vector<double> lengths(m_pieces.size() + 1, 0.0);
  for (std::size_t i = 0; i < m_pieces.size(); ++i) lengths[i + 1] = lengths[i] + m_pieces[i].length();
  const double perimeter = lengths.back();
  m_fractions.resize(lengths.size());
  for (std::size_t i = 0; i < lengths.size(); ++i) m_fractions[i] = lengths[i] / perimeter;
  m_fractions.back() = 1.0;

  // Area and centroid by Green's theorem, Simpson's rule on each piece (exact for segments,
  // about 1e-12 relative for arcs): A = 1/2 int (x dy - y dx), A cx = 1/2 int x^2 dy,
  // A cy = -1/2 int y^2 dx. Coordinates relative to the start point for accuracy.
  const Vector2 base = m_pieces.front().first_point();
  double twice_area = 0.0, x2dy = 0.0, y2dx = 0.0;
  for (const Curve_piece& piece : m_pieces) {
    // Even step counts; arcs at most pi/1024 per step (Simpson's error is then about 1e-13).
    const int steps = piece.kind == Curve_piece::Kind::segment
                          ? 2
                          : 2 * std::max(8, static_cast<int>(std::ceil(std::abs(piece.sweep) / (std::numbers::pi / 512.0))));
    const double length = piece.length();
    for (int k = 0; k <= steps; ++k) {
      const double t = static_cast<double>(k) / steps;
      const double weight = (k == 0 || k == steps ? 1.0 : (k % 2 == 1 ? 4.0 : 2.0)) / (3.0 * steps);
      const Vector2 p = piece.point_at(t) - base;
      const Vector2 d = piece.tangent_at(t) * length;
      twice_area += weight * cross(p, d);
      x2dy += weight * p.x() * p.x() * d.y();
      y2dx += weight * p.y() * p.y() * d.x();
    }
  }
  const double area = 0.5 * twice_area;
  const Vector2 centroid = base + Vector2(0.5 * x2dy / area, -0.5 * y2dx / area);
  double r_max = 0.0;
  for (const Curve_piece& piece : m_pieces) r_max = std::max(r_max, max_distance(piece, centroid));

  std::vector<double> corners;
  for (std::size_t i = 0; i < m_pieces.size(); ++i) {
    const Curve_piece& before = m_pieces[(i + m_pieces.size() - 1) % m_pieces.size()];
    const Vector2 in = before.tangent_at(1.0), out = m_pieces[i].tangent_at(0.0);
    const double turn = std::abs(std::atan2(cross(in, out), in.dot(out)));
    if (turn > options.corner_angle) corners.push_back(m_fractions[i]);
  }
  initialise(perimeter, centroid, r_max, std::move(corners), options);
}

Boundary_point Curve_boundary::evaluate(double s) const {
  const auto it = std::upper_bound(m_fractions.begin(), m_fractions.end(), s);
  const std::size_t k = std::min(static_cast<std::size_t>(std::max<std::ptrdiff_t>(it - m_fractions.begin() - 1, 0)),
                                 m_pieces.size() - 1);
  const double t = std::clamp((s - m_fractions[k]) / (m_fractions[k + 1] - m_fractions[k]), 0.0, 1.0);
  const Curve_piece& piece = m_pieces[k];
  // Counter-clockwise: the interior is on the left of the direction of travel.
  return {piece.point_at(t), perp(piece.tangent_at(t)), true};
}

std::optional<Vector2> Curve_boundary::normals_meet_at() const {
  const Curve_piece& first = m_pieces.front();
  if (first.kind != Curve_piece::Kind::arc) return std::nullopt;
  const double tolerance = 1e-12 * (first.radius + first.centre.norm());
  for (const Curve_piece& piece : m_pieces)
    if (piece.kind != Curve_piece::Kind::arc || (piece.centre - first.centre).norm() > tolerance ||
        std::abs(piece.radius - first.radius) > tolerance)
      return std::nullopt;
  return first.centre;
}

std::string Curve_boundary::description() const {
  std::size_t arcs = 0;
  for (const Curve_piece& piece : m_pieces) arcs += piece.kind == Curve_piece::Kind::arc;
  return "curve of " + std::to_string(m_pieces.size() - arcs) + " segments and " + std::to_string(arcs) + " arcs";
}

}  // namespace poinsot
