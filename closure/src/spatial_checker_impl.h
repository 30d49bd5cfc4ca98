#pragma once
/// \file spatial_checker_impl.h (private)
/// `Spatial_checker`'s state, shared by the files of its methods: FC_Test_1 and FC_Test_2
/// (spatial_checker.cpp), ray shooting and the Qhull hull (spatial_checker_floating.cpp).

#include "spatial_decision.h"
#include "spatial_layout.h"

#include <poinsot/closure/spatial.h>

#include <string>

namespace poinsot {

struct Spatial_checker::Impl {
  explicit Impl(const Spatial_options& options) : options(options), decider(options) {}

  Spatial_options options;
  detail::Spatial_decider decider;
  detail::Spatial_layout layout;  ///< the current grasp's (buffers reused between grasps)
  detail::Span_at span;           ///< FC_Test_2's test (i) at each contact (buffers reused)

  /// validates the grasp and the options; throws `Error` (see `Spatial_checker`).
  void validate(const Grasp_3& grasp) const;

  /// lays the grasp out into `layout` and returns it. \pre the grasp is valid (`validate`).
  const detail::Spatial_layout& lay_out(const Grasp_3& grasp);

  /// returns an empty verdict of `method`: exact when certified, else with the tolerance.
  Verdict start(Method method) const;

  /// writes the decision into the verdict (closure, note, certificate in grasp units).
  void finish(Verdict& verdict, detail::Decision decision, const detail::Spatial_layout& layout, const Grasp_3& grasp);
};

namespace detail {

/// returns a note when a floating-point decider disagrees with the exact verdict (empty when
/// they agree).
std::string disagreement_note(const char* method, Closure floating, Closure exact);

}  // namespace detail
}  // namespace poinsot
