/// \file fixture_locating.cpp
/// Locating analysis (SPEC 11; Asada & By 1985): rank and free motions of the locating
/// matrix, 3-2-1 datums, unloading motions, form closure with the clamps.

#include "fixture_common.h"

#include <poinsot/closure/fixture.h>
#include <poinsot/closure/planar_geometric.h>
#include <poinsot/closure/spatial.h>
#include <poinsot/geometry/error.h>
#include <poinsot/geometry/grasp.h>

#include <algorithm>
#include <sstream>

namespace poinsot {

using namespace fixture_detail;

const char* role_name(Fixture_role role) { return role == Fixture_role::locator ? "locator" : "clamp"; }

const char* motion_kind_name(Part_motion::Kind kind) {
  switch (kind) {
    case Part_motion::Kind::translation: return "translation";
    case Part_motion::Kind::rotation: return "rotation";
    case Part_motion::Kind::screw: return "screw";
  }
  return "translation";
}

template <int D>
Part_motion part_motion(const Eigen::VectorXd& twist, const Eigen::Matrix<double, D, 1>& origin) {
  if (twist.size() != static_cast<Eigen::Index>(twist_size<D>))
    throw Error("part motion: a twist has " + std::to_string(twist_size<D>) + " coordinates in dimension " +
                std::to_string(D) + ", got " + std::to_string(twist.size()));
  if (!twist.allFinite() || !origin.allFinite()) throw Error("part motion: a coordinate is not finite");
  std::vector<Rational> exact(twist_size<D>);
  for (std::size_t k = 0; k < exact.size(); ++k) exact[k] = Rational(twist[static_cast<Eigen::Index>(k)]);
  return exact_motion<D>(exact, origin);
}

template <int D>
Eigen::MatrixXd locating_matrix(const Fixture_layout<D>& layout, std::optional<Fixture_role> role, bool unit_normals) {
  std::vector<std::size_t> indices;
  for (std::size_t i = 0; i < layout.contacts.size(); ++i)
    if (!role || layout.contacts[i].role == *role) indices.push_back(i);
  return floating_rows<D>(layout, indices, unit_normals);
}

namespace {

/// the twist coordinates in the order that puts rotations first in the null space's echelon
/// form, so that its rows with a translation pivot are pure translations.
template <int D>
std::vector<std::size_t> rotations_first() {
  if constexpr (D == 2) return {2, 0, 1};
  else return {3, 4, 5, 0, 1, 2};
}

/// returns a basis of the free motions (exact null space of the exact rows), translations first.
template <int D>
std::vector<Part_motion> free_motions(const Rational_matrix& rows, const Vector<D>& origin) {
  const Rational_matrix basis = detail::null_space(rows, rotations_first<D>());
  std::vector<Part_motion> translations, others;
  for (std::size_t i = 0; i < basis.rows(); ++i) {
    std::vector<Rational> twist(basis.columns());
    for (std::size_t k = 0; k < twist.size(); ++k) twist[k] = basis(i, k);
    Part_motion motion = exact_motion<D>(twist, origin);
    (motion.kind == Part_motion::Kind::translation ? translations : others).push_back(std::move(motion));
  }
  translations.insert(translations.end(), others.begin(), others.end());
  return translations;
}

/// returns whether two normals are parallel with the same sense, exactly.
template <int D>
bool same_direction(const Vector<D>& a, const Vector<D>& b) {
  Rational dot(0);
  for (int k = 0; k < D; ++k) dot += Rational(a[k]) * Rational(b[k]);
  if (!CGAL::is_positive(dot)) return false;
  for (int i = 0; i < D; ++i)
    for (int j = i + 1; j < D; ++j)
      if (Rational(a[i]) * Rational(b[j]) != Rational(a[j]) * Rational(b[i])) return false;
  return true;
}

std::string vector_text(const Eigen::Vector3d& v, int dimension) {
  std::ostringstream text;
  text << '(' << v.x() << ", " << v.y();
  if (dimension == 3) text << ", " << v.z();
  text << ')';
  return text.str();
}

/// returns the 3-2-1 (2D: 2-1) datums of a deterministic layout, or nothing.
template <int D>
std::vector<Datum> datums(const Fixture_layout<D>& layout, const std::vector<std::size_t>& locators) {
  const std::vector<std::size_t> sizes = D == 2 ? std::vector<std::size_t>{2, 1} : std::vector<std::size_t>{3, 2, 1};
  if (locators.size() != (D == 2 ? 3u : 6u)) return {};
  std::vector<std::vector<std::size_t>> groups;
  for (const std::size_t i : locators) {
    auto group = std::find_if(groups.begin(), groups.end(), [&](const std::vector<std::size_t>& g) {
      return same_direction<D>(layout.contacts[g.front()].normal, layout.contacts[i].normal);
    });
    if (group == groups.end()) groups.push_back({i});
    else group->push_back(i);
  }
  std::stable_sort(groups.begin(), groups.end(), [](const auto& a, const auto& b) { return a.size() > b.size(); });
  if (groups.size() != sizes.size()) return {};
  for (std::size_t g = 0; g < groups.size(); ++g)
    if (groups[g].size() != sizes[g]) return {};
  const char* names[3] = {"primary", "secondary", "tertiary"};
  std::vector<Datum> result;
  for (std::size_t g = 0; g < groups.size(); ++g) {
    Datum datum;
    datum.name = names[g];
    datum.locators = groups[g];
    datum.normal.head<D>() = layout.contacts[groups[g].front()].normal.stableNormalized();
    const std::string n = vector_text(datum.normal, D);
    if constexpr (D == 2) {
      datum.explanation = g == 0 ? "two locators along one edge: they stop the translation along " + n + " and the rotation"
                                 : "one locator: it stops the remaining translation, along " + n;
    } else if (g == 0) {
      datum.explanation = "three locators on one plane: they stop the translation along " + n +
                          " and the rotations about the two axes in that plane";
    } else if (g == 1) {
      datum.explanation = "two locators along one line: they stop the translation along " + n +
                          " and the rotation about the primary datum's normal";
    } else {
      datum.explanation = "one locator: it stops the remaining translation, along " + n;
    }
    result.push_back(std::move(datum));
  }
  return result;
}

/// returns a motion that opens every locator, the most in total (sum G dq; see
/// `opening_motion`), or nothing when none exists.
template <int D>
std::optional<Part_motion> unloading_motion(const Fixture_layout<D>& layout, const std::vector<std::size_t>& locators) {
  const double scale = rotation_scale<D>(layout);
  const Eigen::MatrixXd rows = floating_rows<D>(layout, locators, true, scale);
  return opening_motion<D>(rows, rows.colwise().sum().transpose(), scale, layout.origin);
}

template <int D>
Verdict form_closure_verdict(const Fixture_layout<D>& layout) {
  if constexpr (D == 2) {
    std::vector<Contact_2> contacts;
    for (const Fixture_contact<2>& c : layout.contacts) contacts.push_back({c.point, c.normal, 0.0});
    Geometric_options options;
    options.compute_quality = false;
    options.keep_polygon = false;
    options.compute_certificate = false;
    return check_geometric(make_grasp(std::move(contacts), nullptr, layout.origin), options).verdict;
  } else {
    std::vector<Contact_3> contacts;
    for (const Fixture_contact<3>& c : layout.contacts) contacts.push_back({c.point, c.normal, 0.0, Contact_model::hard, 0.0});
    Spatial_options options;
    options.certificate = false;
    return check_spatial(make_grasp(std::move(contacts), layout.origin), Method::fc1, options);
  }
}

}  // namespace

template <int D>
Locating_analysis analyse_locating(const Fixture_layout<D>& layout) {
  validate_layout<D>(layout);
  Locating_analysis analysis;
  analysis.dimension = D;
  const std::vector<std::size_t> locators = contacts_with_role<D>(layout, Fixture_role::locator);
  analysis.locator_count = locators.size();
  analysis.clamp_count = layout.contacts.size() - locators.size();
  const Rational_matrix rows = exact_rows<D>(layout, locators, false);
  analysis.rank = static_cast<int>(detail::reduced_row_echelon(rows).pivots.size());
  analysis.deterministic = analysis.rank == static_cast<int>(twist_size<D>);
  analysis.free_motions = free_motions<D>(rows, layout.origin);
  if (analysis.deterministic) analysis.datums = datums<D>(layout, locators);
  const Verdict verdict = form_closure_verdict<D>(layout);
  analysis.form_closure = verdict.force_closure();
  analysis.marginal = verdict.marginal();
  analysis.unloading_motion = unloading_motion<D>(layout, locators);
  return analysis;
}

template Part_motion part_motion<2>(const Eigen::VectorXd&, const Eigen::Matrix<double, 2, 1>&);
template Part_motion part_motion<3>(const Eigen::VectorXd&, const Eigen::Matrix<double, 3, 1>&);
template Eigen::MatrixXd locating_matrix<2>(const Fixture_layout<2>&, std::optional<Fixture_role>, bool);
template Eigen::MatrixXd locating_matrix<3>(const Fixture_layout<3>&, std::optional<Fixture_role>, bool);
template Locating_analysis analyse_locating<2>(const Fixture_layout<2>&);
template Locating_analysis analyse_locating<3>(const Fixture_layout<3>&);

}  // namespace poinsot
