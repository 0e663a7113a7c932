#pragma once
/// \file
/// rogue::ompl::RogueTree: the whole RoGuE method for an OMPL robot. The user hands a steering
/// controller (a callback u = f(x, q), or OMPL's StatePropagator::steer where canSteer()), builds
/// the Roadmap with Gaps once over a milestone grid (in parallel; save_roadmap / load_roadmap of
/// rogue/roadmap/roadmap_io.hpp keep it), and plans with RoGuE-guided DIRT as an
/// ompl::base::Planner.
///
/// "Roadmaps with Gaps over Controllers: Achieving Efficiency in Planning under Dynamics",
/// A. Sivaramakrishnan, S. Tangirala, E. Granados, N. R. Carver, K. E. Bekris, IROS 2024.
///
/// The planner is rogue::RogueTree (rogue/rogue_tree.hpp) on OmplProblem<N, M, K>: the
/// configuration is the first K values of the state (K = 3: x, y, heading of an SE2 space), the
/// roadmap is over those, and the query's goal configuration is a sample of the goal, which must
/// therefore be an ompl::base::GoalSampleableRegion. Everything rogue::ompl::Dirt says about
/// termination, solutions and planner data holds here too (planners.hpp).
///
/// Usage:
///   rogue::ompl::CallbackController<5, 2, 3> pi(my_control_law);
///   auto roadmap = std::make_shared<const rogue::Roadmap<Eigen::Vector3d>>(
///       rogue::ompl::build_roadmap(si, pi, rogue::se2_grid(lower, upper, 1.0)));
///   ss.setPlanner(std::make_shared<rogue::ompl::RogueTree<5, 2, 3>>(si, pi, roadmap));

#include "rogue/base/cxx20.hpp"  // first: a build below C++20 stops with one clear message

#include <algorithm>
#include <functional>
#include <memory>
#include <stdexcept>
#include <utility>

#include <ompl/base/goals/GoalSampleableRegion.h>

#include "rogue/ompl/planners.hpp"
#include "rogue/roadmap/builder.hpp"
#include "rogue/rogue_tree.hpp"

namespace rogue::ompl {

/// A goal-reaching controller given as a function of our vectors: u = f(x, q), q the first K
/// values of a goal state. Copies share the function object's captures as std::function copies
/// them: give it captures that are safe on several threads (the roadmap builds in parallel).
template <int N, int M, int K>
class CallbackController {
 public:
  using State = Eigen::Matrix<double, N, 1>;
  using Control = Eigen::Matrix<double, M, 1>;
  using Config = Eigen::Matrix<double, K, 1>;
  using Function = std::function<Control(const State&, const Config&)>;

  explicit CallbackController(Function f) : f_(std::move(f)) {
    if (!f_) throw std::invalid_argument("rogue::ompl::CallbackController: empty function");
  }
  Control control(const State& x, const Config& q) const { return f_(x, q); }

 private:
  Function f_;
};

/// OMPL's StatePropagator::steer as the controller: the control steer(x, M^-1(q)) returns.
/// Where steer fails, the control is 0 clamped into the control bounds (hold still). Throws
/// std::invalid_argument when the propagator cannot steer (canSteer() is false).
template <int N, int M, int K>
CallbackController<N, M, K> steering_controller(const oc::SpaceInformationPtr& si) {
  if (!si->getStatePropagator() || !si->getStatePropagator()->canSteer())
    throw std::invalid_argument(
        "rogue::ompl::steering_controller: the StatePropagator cannot steer (canSteer() is "
        "false); hand a CallbackController instead");
  struct Steer {
    OmplSystem<N, M, K> system;
    ScratchState from, to;
    ScratchControl control;
    typename OmplSystem<N, M, K>::Control hold;
    Eigen::Matrix<double, M, 1> operator()(const Eigen::Matrix<double, N, 1>& x,
                                           const Eigen::Matrix<double, K, 1>& q) const {
      system.states().to_state(x, from.get());
      system.states().to_state(system.from_config(q), to.get());
      double duration = 0.0;
      if (!system.space_information()->getStatePropagator()->steer(from.get(), to.get(),
                                                                   control.get(), duration))
        return hold;
      return system.to_vector(control.get());
    }
  };
  OmplSystem<N, M, K> system(si);
  typename OmplSystem<N, M, K>::Control hold;
  const auto* cs = si->getControlSpace()->template as<oc::RealVectorControlSpace>();
  for (int i = 0; i < M; ++i)
    hold[i] = std::clamp(0.0, cs->getBounds().low[i], cs->getBounds().high[i]);
  return CallbackController<N, M, K>(Steer{system, ScratchState(si->getStateSpace()),
                                           ScratchState(si->getStateSpace()),
                                           ScratchControl(si->getControlSpace()), hold});
}

/// The Roadmap with Gaps for the OMPL robot: rogue::build_roadmap over the valid milestones of
/// `grid`, each edge a rollout of `controller` checked with OMPL's validity checker, on
/// params.threads threads (all cores by default). Keep it with save_roadmap; load_roadmap checks
/// its fingerprint against roadmap_fingerprint(OmplSystem<N, M, K>(si), metric, grid, params).
template <int N, int M, int K>
Roadmap<Eigen::Matrix<double, K, 1>> build_roadmap(
    const oc::SpaceInformationPtr& si, const CallbackController<N, M, K>& controller,
    const MilestoneGrid<Eigen::Matrix<double, K, 1>>& grid, const RoadmapBuildParams& params = {}) {
  const OmplSystem<N, M, K> system(si);
  return rogue::build_roadmap<ompl_check>(system, OmplValidity<N>(si), controller,
                                          system.config_metric(), grid, params);
}

/// RoGuE-guided DIRT (the paper's settings by default: blossom 1, no pruning) as an OMPL planner.
template <int N, int M, int K>
class RogueTree
    : public TreePlanner<rogue::RogueTree<OmplProblem<N, M, K>, CallbackController<N, M, K>,
                                          propagator<ompl_check>>,
                         N, M, K> {
  using Base = TreePlanner<
      rogue::RogueTree<OmplProblem<N, M, K>, CallbackController<N, M, K>, propagator<ompl_check>>,
      N, M, K>;

 public:
  using RoadmapType = typename Base::PlannerType::RoadmapType;

  /// Throws std::invalid_argument for a null or empty roadmap.
  RogueTree(const oc::SpaceInformationPtr& si, CallbackController<N, M, K> controller,
            std::shared_ptr<const RoadmapType> roadmap, RogueTreeParams params = {})
      : Base(si, "rogue_RogueTree", true),
        controller_(std::move(controller)),
        roadmap_(std::move(roadmap)),
        params_(params) {
    if (!roadmap_ || roadmap_->empty())
      throw std::invalid_argument("rogue_RogueTree: the roadmap has no milestones");
    this->template declareParam<int>("blossom", this, &RogueTree::set_blossom, &RogueTree::blossom,
                                     "1:1:20");
    this->template declareParam<bool>("pruning", this, &RogueTree::set_pruning, &RogueTree::pruning,
                                      "0,1");
  }
  void set_blossom(int k) {
    if (k < 1)
      throw ::ompl::Exception("rogue_RogueTree: blossom must be >= 1, got " + std::to_string(k));
    params_.dirt.blossom = k;
    this->clear();
  }
  int blossom() const { return params_.dirt.blossom; }
  void set_pruning(bool on) {
    params_.dirt.pruning = on;
    this->clear();
  }
  bool pruning() const { return params_.dirt.pruning; }

 protected:
  std::unique_ptr<typename Base::PlannerType> build(typename Base::ProblemType problem,
                                                    std::uint64_t seed) const override {
    if (!dynamic_cast<const ob::GoalSampleableRegion*>(this->pdef_->getGoal().get()))
      throw std::invalid_argument(
          "rogue_RogueTree: the goal must be an ompl::base::GoalSampleableRegion (its sample is "
          "the configuration the roadmap is connected to)");
    RogueTreeParams p = params_;
    p.random = this->random_params();
    return std::make_unique<typename Base::PlannerType>(std::move(problem), controller_, roadmap_,
                                                        p, seed);
  }

 private:
  CallbackController<N, M, K> controller_;
  std::shared_ptr<const RoadmapType> roadmap_;
  RogueTreeParams params_;
};

}  // namespace rogue::ompl
