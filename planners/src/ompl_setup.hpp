// OMPL pieces shared by the planner and the benchmark: the state space over the world's bounds,
// validity of the vehicle's ball, pitch-limited motions, seeded sampling, planners by name.
#pragma once

#include <cmath>
#include <functional>
#include <map>
#include <string>

#include <ompl/base/DiscreteMotionValidator.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/base/StateSampler.h>
#include <ompl/base/spaces/DubinsStateSpace.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/geometric/planners/informedtrees/BITstar.h>
#include <ompl/geometric/planners/prm/PRMstar.h>
#include <ompl/geometric/planners/rrt/InformedRRTstar.h>
#include <ompl/geometric/planners/rrt/RRT.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/geometric/planners/rrt/RRTstar.h>

#include <auvnav/maps/world_map.hpp>
#include <auvnav/sim/rng.hpp>

namespace auvnav::planners::detail {

namespace ob = ompl::base;
namespace og = ompl::geometric;
using sim::Vec3;

inline Vec3 to_vec(const ob::State* s) {
  const auto* v = s->as<ob::RealVectorStateSpace::StateType>();
  return {v->values[0], v->values[1], v->values[2]};
}

inline void set(ob::State* s, const Vec3& p) {
  auto* v = s->as<ob::RealVectorStateSpace::StateType>();
  v->values[0] = p.x(), v->values[1] = p.y(), v->values[2] = p.z();
}

// States of the Dubins-and-depth space: (x, y, yaw) on a Dubins curve, and z.
inline const ob::SE2StateSpace::StateType* plan_view(const ob::State* s) {
  return s->as<ob::CompoundState>()->as<ob::SE2StateSpace::StateType>(0);
}
inline Vec3 dubins_position(const ob::State* s) {
  const auto* c = s->as<ob::CompoundState>();
  return {plan_view(s)->getX(), plan_view(s)->getY(),
          c->as<ob::RealVectorStateSpace::StateType>(1)->values[0]};
}
// OMPL's SO2 holds [-pi, pi) and asserts (aborting the process) on an angle outside it, where
// headings come as (-pi, pi] (sim::wrap_angle: due west is pi) or unwrapped (a mission's 270 deg).
inline double so2_angle(double yaw) {
  const double a = std::remainder(yaw, 2 * sim::kPi);
  return a >= sim::kPi ? a - 2 * sim::kPi : a;
}
inline void set_dubins(ob::State* s, const Vec3& p, double yaw) {
  auto* c = s->as<ob::CompoundState>();
  auto* se2 = c->as<ob::SE2StateSpace::StateType>(0);
  se2->setXY(p.x(), p.y());
  se2->setYaw(so2_angle(yaw));
  c->as<ob::RealVectorStateSpace::StateType>(1)->values[0] = p.z();
}

// How a space's states give the vehicle's position and a motion's length in plan view.
struct StateGeometry {
  Vec3 (*position)(const ob::State*) = &to_vec;
  // 0 for straight segments (the plan-view distance of the end points).
  double (*horizontal)(const ob::StateSpace&, const ob::State*, const ob::State*) = nullptr;
};

inline double dubins_horizontal(const ob::StateSpace& space, const ob::State* a,
                                const ob::State* b) {
  const auto& compound = *space.as<ob::CompoundStateSpace>();
  return compound.getSubspace(0)->distance(a->as<ob::CompoundState>()->components[0],
                                           b->as<ob::CompoundState>()->components[0]);
}
inline StateGeometry dubins_geometry() {
  return {&dubins_position, &dubins_horizontal};
}

// The vehicle as a ball of planning_radius, checked against the static world.
class WorldValidity final : public ob::StateValidityChecker {
 public:
  WorldValidity(const ob::SpaceInformationPtr& si, const maps::WorldMap& world, double radius,
                StateGeometry geometry = {})
      : ob::StateValidityChecker(si), world_(world), radius_(radius), geometry_(geometry) {
    specs_.clearanceComputationType = ob::StateValidityCheckerSpecs::EXACT;
  }
  bool isValid(const ob::State* s) const override {
    return world_.is_valid(geometry_.position(s), radius_);
  }
  double clearance(const ob::State* s) const override {
    return world_.static_clearance(geometry_.position(s)) - radius_;
  }

 private:
  const maps::WorldMap& world_;
  double radius_;
  StateGeometry geometry_;
};

// Segments steeper than the vehicle's flight-path limit are invalid motions.
class PitchLimitedMotion final : public ob::DiscreteMotionValidator {
 public:
  PitchLimitedMotion(const ob::SpaceInformationPtr& si, double max_angle,
                     StateGeometry geometry = {})
      : ob::DiscreteMotionValidator(si), tan_max_(std::tan(max_angle)), geometry_(geometry) {}
  bool checkMotion(const ob::State* a, const ob::State* b) const override {
    return flyable(a, b) && ob::DiscreteMotionValidator::checkMotion(a, b);
  }
  bool checkMotion(const ob::State* a, const ob::State* b,
                   std::pair<ob::State*, double>& last_valid) const override {
    if (!flyable(a, b)) {
      last_valid.second = 0.0;
      if (last_valid.first) si_->copyState(last_valid.first, a);
      return false;
    }
    return ob::DiscreteMotionValidator::checkMotion(a, b, last_valid);
  }

 private:
  bool flyable(const ob::State* a, const ob::State* b) const {
    const Vec3 d = geometry_.position(b) - geometry_.position(a);
    const double run = geometry_.horizontal ? geometry_.horizontal(*si_->getStateSpace(), a, b)
                                            : std::hypot(d.x(), d.y());
    return std::abs(d.z()) <= tan_max_ * run + 1e-9;
  }
  double tan_max_;
  StateGeometry geometry_;
};

// Uniform sampling from auvnav's seeded generator, so that a plan is a function of its seed.
class SeededSampler final : public ob::StateSampler {
 public:
  SeededSampler(const ob::StateSpace* space, std::uint64_t seed)
      : ob::StateSampler(space), rng_(seed) {}
  void sampleUniform(ob::State* s) override {
    const auto& b = space_->as<ob::RealVectorStateSpace>()->getBounds();
    auto* v = s->as<ob::RealVectorStateSpace::StateType>();
    for (int i = 0; i < 3; ++i)
      v->values[i] =
          rng_.uniform(b.low[static_cast<std::size_t>(i)], b.high[static_cast<std::size_t>(i)]);
  }
  void sampleUniformNear(ob::State* s, const ob::State* near, double distance) override {
    auto* v = s->as<ob::RealVectorStateSpace::StateType>();
    const auto* n = near->as<ob::RealVectorStateSpace::StateType>();
    for (int i = 0; i < 3; ++i)
      v->values[i] = n->values[i] + rng_.uniform(-distance, distance);
    space_->enforceBounds(s);
  }
  void sampleGaussian(ob::State* s, const ob::State* mean, double stddev) override {
    auto* v = s->as<ob::RealVectorStateSpace::StateType>();
    const auto* m = mean->as<ob::RealVectorStateSpace::StateType>();
    for (int i = 0; i < 3; ++i)
      v->values[i] = m->values[i] + stddev * rng_.normal();
    space_->enforceBounds(s);
  }

 private:
  sim::Rng rng_;
};

// R^3 whose samplers all draw from auvnav's generator, including those OMPL allocates as
// "default" (the informed samplers' base sampler). Every sampler of a space draws the same
// stream, so a plan is a function of its seed; a benchmark moves to the next stream before each
// run, so that its runs differ.
class SeededSpace final : public ob::RealVectorStateSpace {
 public:
  explicit SeededSpace(std::uint64_t seed) : ob::RealVectorStateSpace(3), seed_(seed) {}
  ob::StateSamplerPtr allocDefaultStateSampler() const override {
    return std::make_shared<SeededSampler>(this,
                                           stream_ == 0 ? seed_ : sim::mix_seed(seed_, stream_));
  }
  void next_stream() { ++stream_; }

 private:
  std::uint64_t seed_;
  std::uint64_t stream_ = 0;
};

// Dubins curves of a turning radius in plan view, depth linear along them: the space in which
// a straight-segment plan is made flyable (no planner samples it).
class DubinsDepthSpace final : public ob::CompoundStateSpace {
 public:
  DubinsDepthSpace(const maps::Bounds& b, double turning_radius) {
    auto plan = std::make_shared<ob::DubinsStateSpace>(turning_radius);
    ob::RealVectorBounds xy(2);
    xy.setLow(0, b.min.x()), xy.setHigh(0, b.max.x());
    xy.setLow(1, b.min.y()), xy.setHigh(1, b.max.y());
    plan->setBounds(xy);
    auto depth = std::make_shared<ob::RealVectorStateSpace>(1);
    depth->setBounds(b.min.z(), b.max.z());
    addSubspace(plan, 1.0);
    addSubspace(depth, 1.0);
    lock();
  }
};

// A planner whose own draws (goal bias, roadmap growth) come from a given seed instead of OMPL's
// process-wide generator, whose seeds depend on how many generators the process made before.
template <class P>
ob::PlannerPtr seeded(const ob::SpaceInformationPtr& si, std::uint64_t seed) {
  struct Seeded final : P {
    Seeded(const ob::SpaceInformationPtr& s, std::uint64_t k) : P(s) {
      this->rng_.setLocalSeed(
          static_cast<std::uint_fast32_t>(sim::stream_seed(k, sim::RngStream::kPlannerSampler)));
    }
  };
  return std::make_shared<Seeded>(si, seed);
}

using PlannerFactory =
    std::function<ob::PlannerPtr(const ob::SpaceInformationPtr&, std::uint64_t seed)>;

inline const std::map<std::string, PlannerFactory>& planner_table() {
  // BITstar keeps its generator private; its samples come from the space's seeded samplers.
  static const std::map<std::string, PlannerFactory> table{
      {"RRTConnect", [](const auto& si, auto seed) { return seeded<og::RRTConnect>(si, seed); }},
      {"RRT", [](const auto& si, auto seed) { return seeded<og::RRT>(si, seed); }},
      {"RRTstar", [](const auto& si, auto seed) { return seeded<og::RRTstar>(si, seed); }},
      {"InformedRRTstar",
       [](const auto& si, auto seed) { return seeded<og::InformedRRTstar>(si, seed); }},
      {"BITstar",
       [](const auto& si, auto) { return std::make_shared<og::BITstar>(si, "kBITstar"); }},
      {"PRMstar", [](const auto& si, auto seed) { return seeded<og::PRMstar>(si, seed); }},
  };
  return table;
}

// The state space over the world's bounds, checked at the map's resolution (OMPL's default of
// 1 % of the extent steps over thin obstacles), sampling from `seed`.
inline std::shared_ptr<SeededSpace> make_space(const maps::WorldMap& world, std::uint64_t seed) {
  auto space = std::make_shared<SeededSpace>(seed);
  ob::RealVectorBounds bounds(3);
  for (int i = 0; i < 3; ++i) {
    bounds.setLow(static_cast<unsigned>(i), world.bounds().min[i]);
    bounds.setHigh(static_cast<unsigned>(i), world.bounds().max[i]);
  }
  space->setBounds(bounds);
  space->setLongestValidSegmentFraction(world.resolution() / space->getMaximumExtent());
  return space;
}

inline void configure(const ob::SpaceInformationPtr& si, const maps::WorldMap& world, double radius,
                      double max_flight_path_angle, StateGeometry geometry = {}) {
  si->setStateValidityChecker(std::make_shared<WorldValidity>(si, world, radius, geometry));
  si->setMotionValidator(std::make_shared<PitchLimitedMotion>(si, max_flight_path_angle, geometry));
  si->setup();
}

}  // namespace auvnav::planners::detail
