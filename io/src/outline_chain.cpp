#include "outline_chain.h"

#include <poinsot/geometry/error.h>

#include <Eigen/Geometry>

#include <cmath>
#include <sstream>

namespace poinsot::detail {
namespace {

std::string point_text(const Vector2& p) {
  std::ostringstream text;
  text.precision(10);
  text << "(" << p.x() << ", " << p.y() << ")";
  return text.str();
}

Vector2 group_start(const Piece_group& group) { return group.pieces.front().piece.first_point(); }
Vector2 group_end(const Piece_group& group) { return group.pieces.back().piece.last_point(); }

void reverse_group(Piece_group& group) {
  std::vector<Labelled_piece> reversed;
  for (auto it = group.pieces.rbegin(); it != group.pieces.rend(); ++it)
    reversed.push_back({it->piece.reversed(), it->label});
  group.pieces = std::move(reversed);
}

/// makes a segment start exactly where the previous piece ends (CAD files round points).
void snap(Curve_piece& piece, const Vector2& previous_end) {
  if (piece.kind == Curve_piece::Kind::segment) piece.start = previous_end;
}

}  // namespace

Outline chain_outline(std::vector<Piece_group> groups, const std::string& source) {
  std::erase_if(groups, [](const Piece_group& g) { return g.pieces.empty(); });
  if (groups.empty()) throw Error(source + ": no outline: the drawing has no LINE, ARC, CIRCLE or polyline entity");
  Eigen::AlignedBox2d box;
  for (const Piece_group& group : groups)
    for (const Labelled_piece& p : group.pieces) box.extend(p.piece.first_point()), box.extend(p.piece.last_point());
  const double tolerance = 1e-6 * std::max(box.sizes().maxCoeff(), 1e-300);
  auto near = [&](const Vector2& a, const Vector2& b) { return (a - b).norm() <= tolerance; };

  std::vector<bool> used(groups.size(), false);
  Piece_group chain = groups.front();
  used[0] = true;
  if (!chain.closed) {
    while (!near(group_end(chain), group_start(chain)) || chain.pieces.size() < 2) {
      const Vector2 end = group_end(chain);
      std::vector<std::size_t> candidates;
      for (std::size_t g = 0; g < groups.size(); ++g)
        if (!used[g] && !groups[g].closed && (near(group_start(groups[g]), end) || near(group_end(groups[g]), end)))
          candidates.push_back(g);
      if (candidates.empty())
        throw Error(source + ": open outline: nothing continues from " + point_text(end) + ", the end of " +
                    chain.pieces.back().label);
      if (candidates.size() > 1)
        throw Error(source + ": branching outline at " + point_text(end) + ": both " +
                    groups[candidates[0]].pieces.front().label + " and " + groups[candidates[1]].pieces.front().label +
                    " continue from there");
      Piece_group next = groups[candidates[0]];
      used[candidates[0]] = true;
      if (!near(group_start(next), end)) reverse_group(next);
      for (Labelled_piece& p : next.pieces) chain.pieces.push_back(std::move(p));
    }
  }
  for (std::size_t g = 0; g < groups.size(); ++g)
    if (!used[g])
      throw Error(source + ": more than one outline (holes and separate parts are not supported): " +
                  groups[g].pieces.front().label + " is not part of the outline that starts with " +
                  chain.pieces.front().label);
  Outline outline;
  outline.source = source;
  for (std::size_t i = 0; i < chain.pieces.size(); ++i) {
    Curve_piece piece = chain.pieces[i].piece;
    if (i > 0) snap(piece, outline.pieces.back().last_point());
    outline.pieces.push_back(piece);
  }
  // Close exactly: the last segment ends at the first point.
  Curve_piece& last = outline.pieces.back();
  if (last.kind == Curve_piece::Kind::segment) last.end = outline.pieces.front().first_point();
  return outline;
}

}  // namespace poinsot::detail
