// Every library the design names is found, linked and does one real piece of work, so that
// nothing about the toolchain is left for later issues to discover.
#include <memory>

#include <Eigen/Core>
#include <fcl/narrowphase/collision.h>
#include <fcl/narrowphase/distance.h>
#include <gtest/gtest.h>
#include <octomap/octomap.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/geometric/SimpleSetup.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <torch/torch.h>

TEST(Toolchain, OctoMapStoresAndFindsAnOccupiedCell) {
  octomap::OcTree tree(0.25);
  tree.updateNode(octomap::point3d(1.0f, 2.0f, 3.0f), true);
  const octomap::OcTreeNode* node = tree.search(1.0, 2.0, 3.0);
  ASSERT_NE(node, nullptr);
  EXPECT_TRUE(tree.isNodeOccupied(node));
}

TEST(Toolchain, FclMeasuresTheGapBetweenTwoSpheres) {
  using S = double;
  auto a = std::make_shared<fcl::Sphere<S>>(1.0), b = std::make_shared<fcl::Sphere<S>>(0.5);
  fcl::Transform3<S> ta = fcl::Transform3<S>::Identity(), tb = fcl::Transform3<S>::Identity();
  tb.translation() << 3.0, 0.0, 0.0;
  fcl::CollisionObject<S> oa(a, ta), ob(b, tb);
  fcl::DistanceRequest<S> req;
  fcl::DistanceResult<S> res;
  fcl::distance(&oa, &ob, req, res);
  EXPECT_NEAR(res.min_distance, 1.5, 1e-9);
}

TEST(Toolchain, OmplFindsAPathAroundAWall) {
  namespace ob = ompl::base;
  auto space = std::make_shared<ob::RealVectorStateSpace>(2);
  space->setBounds(0.0, 10.0);
  ompl::geometric::SimpleSetup setup(space);
  setup.setStateValidityChecker([](const ob::State* s) {
    const auto* v = s->as<ob::RealVectorStateSpace::StateType>();
    return !(v->values[0] > 4.0 && v->values[0] < 6.0 && v->values[1] < 8.0);  // a wall with a gap
  });
  ob::ScopedState<> start(space), goal(space);
  start[0] = 1.0, start[1] = 1.0, goal[0] = 9.0, goal[1] = 1.0;
  setup.setStartAndGoalStates(start, goal);
  setup.setPlanner(std::make_shared<ompl::geometric::RRTConnect>(setup.getSpaceInformation()));
  ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
  ASSERT_EQ(setup.solve(5.0), ob::PlannerStatus::EXACT_SOLUTION);
  EXPECT_GT(setup.getSolutionPath().length(), 8.0);  // the straight line (8 m) is blocked
}

TEST(Toolchain, LibTorchTrainsOneGradientStep) {
  torch::manual_seed(0);
  torch::nn::Linear net(3, 1);
  torch::optim::SGD opt(net->parameters(), 0.1);
  const torch::Tensor x = torch::randn({64, 3}), y = x.sum(1, true);
  const double before = torch::mse_loss(net(x), y).item<double>();
  for (int i = 0; i < 20; ++i) {
    opt.zero_grad();
    torch::Tensor loss = torch::mse_loss(net(x), y);
    loss.backward();
    opt.step();
  }
  EXPECT_LT(torch::mse_loss(net(x), y).item<double>(), 0.5 * before);
}
