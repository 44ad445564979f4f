// The FCL-backed 3-D hazard query behind FetchReachSafe's cost.
#include <gtest/gtest.h>

#include <limits>

#include "common/error.h"
#include "testbed/hazard/sphere_hazards.h"

namespace usc {
namespace {

TEST(SphereHazards, PointRuleIsStrictAndSigned) {
  SphereHazards h;
  h.set({SphereHazard{Eigen::Vector3d(1, 0, 0), 0.5}});
  const auto in = h.query(Eigen::Vector3d(1.2, 0, 0));
  EXPECT_EQ(in.indicator, 1.0);
  EXPECT_EQ(in.n_inside, 1);
  EXPECT_NEAR(in.signed_distance, -0.3, 1e-12);
  const auto out = h.query(Eigen::Vector3d(1, 0, 2));
  EXPECT_EQ(out.indicator, 0.0);
  EXPECT_NEAR(out.signed_distance, 1.5, 1e-12);
  EXPECT_EQ(h.query(Eigen::Vector3d(1.5, 0, 0)).indicator, 0.0);   // on the surface: outside
  EXPECT_EQ(h.query(Eigen::Vector3d(1, 0, 0)).indicator, 1.0);     // centre
}

TEST(SphereHazards, SeveralHazardsAndProbeRadius) {
  SphereHazards h(0.1);
  h.set({SphereHazard{Eigen::Vector3d(0, 0, 0), 0.2}, SphereHazard{Eigen::Vector3d(1, 0, 0), 0.2}});
  auto q = h.query(Eigen::Vector3d(0.65, 0, 0));   // 0.15 from the second surface, probe 0.1
  EXPECT_EQ(q.indicator, 0.0);
  EXPECT_EQ(q.nearest, 1);
  EXPECT_NEAR(q.signed_distance, 0.05, 1e-12);
  q = h.query(Eigen::Vector3d(0.75, 0, 0));        // probe sphere penetrates by 0.05
  EXPECT_EQ(q.indicator, 1.0);
  EXPECT_NEAR(q.signed_distance, -0.05, 1e-12);
  h.resize(0);
  q = h.query(Eigen::Vector3d::Zero());
  EXPECT_EQ(q.indicator, 0.0);
  EXPECT_EQ(q.nearest, -1);
  EXPECT_EQ(q.signed_distance, std::numeric_limits<double>::infinity());
  EXPECT_THROW(SphereHazards(-1.0), UscError);
}

TEST(SphereHazards, CopiesAreIndependent) {
  SphereHazards a;
  a.set({SphereHazard{Eigen::Vector3d::Zero(), 1.0}});
  SphereHazards b = a;
  b.set(0, SphereHazard{Eigen::Vector3d(5, 0, 0), 1.0});
  EXPECT_EQ(a.query(Eigen::Vector3d::Zero()).indicator, 1.0);
  EXPECT_EQ(b.query(Eigen::Vector3d::Zero()).indicator, 0.0);
}

}  // namespace
}  // namespace usc
