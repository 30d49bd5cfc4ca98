// Checks grasps with known answers through the installed poinsot::closure (SPEC 2): two
// antipodal fingers with friction hold a planar part (force closure, Nguyen 1988); without
// friction the two forces are collinear and only balance (marginal). Exit 0 when both agree.
#include <poinsot/closure/planar_geometric.h>
#include <poinsot/closure/spatial.h>

#include <cstdio>

int main() {
  using namespace poinsot;
  const auto antipodal = [](double mu) {
    return make_grasp({Contact_2{{-1.0, 0.0}, {1.0, 0.0}, mu}, Contact_2{{1.0, 0.0}, {-1.0, 0.0}, mu}});
  };
  const Closure with_friction = check_geometric(antipodal(0.5)).verdict.closure;
  const Closure frictionless = check_geometric(antipodal(0.0)).verdict.closure;
  // Spatial: two antipodal hard fingers cannot resist torque about their axis (not FC).
  const Grasp_3 pinch = make_grasp({Contact_3{{-1.0, 0.0, 0.0}, {1.0, 0.0, 0.0}, 0.5},
                                    Contact_3{{1.0, 0.0, 0.0}, {-1.0, 0.0, 0.0}, 0.5}});
  const Closure spatial = check_spatial(pinch, Method::fc1).closure;
  std::printf("antipodal mu 0.5: %s; mu 0: %s; spatial pinch: %s\n", closure_name(with_friction).data(),
              closure_name(frictionless).data(), closure_name(spatial).data());
  const bool right = with_friction == Closure::force_closure && frictionless == Closure::marginal &&
                     spatial != Closure::force_closure;
  return right ? 0 : 1;
}
