#pragma once
/// \file outline_chain.h
/// Chaining loose outline pieces (DXF entities) into one closed outline (private to io).

#include <poinsot/io/outline.h>

#include <string>
#include <vector>

namespace poinsot::detail {

/// A piece of a drawing with the entity it came from ("LINE (handle 1F, entity 3)").
struct Labelled_piece {
  Curve_piece piece;
  std::string label;
};

/// A run of pieces from one entity: an already closed loop (closed polyline, circle) or an
/// open chain to be joined with others.
struct Piece_group {
  std::vector<Labelled_piece> pieces;
  bool closed = false;
};

/// joins the groups end to end (reversing groups as needed) into the one closed outline,
/// starting with the first group; end points match within `1e-6` of the drawing's size.
/// Throws `Error` prefixed by `source` for no pieces, an open or branching chain, or more
/// than one outline.
Outline chain_outline(std::vector<Piece_group> groups, const std::string& source);

}  // namespace poinsot::detail
