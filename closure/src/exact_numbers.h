#pragma once
/// \file exact_numbers.h (private)
/// The one choice of CGAL kernels and number types for closure's exact layer (STYLE 3):
/// every exact decision in closure/ is made with these.
///
/// * `Kernel` (Epick): exact predicates on doubles, interval-filtered; for orientation tests
///   on input points and vectors.
/// * `Exact_kernel` (Epeck): lazy exact constructions, where a constructed point (an exact
///   torque, an exact wrench) feeds a later predicate (hulls).
/// * `Interval`: CGAL intervals without per-operation rounding-mode switches; use them
///   inside a `Protect_rounding` guard (upward rounding), as every caller here does.
/// * `Rational`: exact rationals (GMP), for the rare cases the filters cannot decide and for
///   anything that divides.
/// * `Exact_float`: CGAL::Mpzf, exact sums and products of binary floating point without a
///   rational's gcds, where nothing divides.
/// * `Exact_lp_number`: CGAL::Gmpzf, the exact type CGAL's LP solver advises for double input.

#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Exact_rational.h>
#include <CGAL/Gmpzf.h>
#include <CGAL/Interval_nt.h>
#include <CGAL/Mpzf.h>

namespace poinsot::detail {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Exact_kernel = CGAL::Exact_predicates_exact_constructions_kernel;
using Interval = CGAL::Interval_nt<false>;
using Protect_rounding = CGAL::Protect_FPU_rounding<true>;
using Rational = CGAL::Exact_rational;
using Exact_float = CGAL::Mpzf;
using Exact_lp_number = CGAL::Gmpzf;

}  // namespace poinsot::detail
