#pragma once
/// \file
/// rogue::ompl::Dirt and rogue::ompl::Rrt: our header-only DIRT and RRT with the Random
/// expansion, as ompl::base::Planners over an ompl::control::SpaceInformation.
///
/// DIRT: Z. Littlefield and K. E. Bekris, "Efficient and Asymptotically Optimal Kinodynamic
/// Motion Planning via Dominance-Informed Regions", IROS 2018 (rogue/planners/dirt.hpp).
/// RRT: S. M. LaValle and J. J. Kuffner, "Randomized Kinodynamic Planning", IJRR 2001.
///
/// The algorithm is rogue::Dirt / rogue::Rrt itself, run on the OMPL problem through the
/// adapters of rogue/ompl/space.hpp and propagated by OmplPropagator (rogue/ompl/propagator.hpp);
/// this file only translates OMPL's conventions:
/// - the termination condition is checked once per iteration (a condition that counts its calls
///   caps a run by iterations);
/// - random control durations are the SpaceInformation's min and max control duration (steps);
/// - every better exact solution is added to the ProblemDefinition as it is found (and given to
///   its intermediate-solution callback); DIRT keeps improving until the condition ends it, RRT
///   returns at its first exact solution, as OMPL's RRT does;
/// - with no exact solution, the plan to the node closest to the goal (OMPL's distance to the
///   goal) is added as approximate, with that distance as its difference;
/// - getPlannerData gives the live tree: its states, one PlannerDataEdgeControl per edge, the
///   root as start vertex and nodes inside the goal as goal vertices;
/// - parameters (declareParam): blossom, pruning (DIRT), goal_bias (RRT), max_speed (the goal
///   heuristic's speed bound, see SystemParams) and seed (0: drawn from OMPL's RNG each time the
///   planner is cleared, so that ompl::tools::Benchmark's runs differ and OMPL's global seed
///   reproduces them).
/// Every returned plan was re-propagated by the planner's propagator (rogue::validate_solution);
/// a plan that fails that check is reported as an error, never as a solution.
///
/// N is the number of real values of the state space, M the control dimension; a mismatch with
/// the SpaceInformation is an error at the first solve(). Usage:
///   ss.setPlanner(std::make_shared<rogue::ompl::Dirt<3, 2>>(ss.getSpaceInformation()));

#include "rogue/base/cxx20.hpp"  // first: a build below C++20 stops with one clear message

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <ompl/base/Planner.h>
#include <ompl/control/PathControl.h>
#include <ompl/control/PlannerData.h>
#include <ompl/util/RandomNumbers.h>

#include "rogue/ompl/propagator.hpp"
#include "rogue/ompl/space.hpp"
#include "rogue/planners/dirt.hpp"
#include "rogue/planners/rrt.hpp"

namespace rogue::ompl {

/// The OMPL planner around one of our planners (PlannerT: rogue::Dirt, rogue::Rrt or
/// rogue::RogueTree over OmplProblem<N, M, K>); the classes below say how to build it.
template <class PlannerT, int N, int M, int K = N>
class TreePlanner : public ob::Planner {
 public:
  using ProblemType = OmplProblem<N, M, K>;
  using PlannerType = PlannerT;

  TreePlanner(const oc::SpaceInformationPtr& si, const std::string& name, bool optimizing)
      : ob::Planner(si, name), si_control_(si) {
    specs_.approximateSolutions = true;
    specs_.optimizingPaths = optimizing;
    specs_.directed = true;
    declareParam<double>("max_speed", this, &TreePlanner::set_max_speed, &TreePlanner::max_speed,
                         "0.:1.:100.");
    declareParam<unsigned>("seed", this, &TreePlanner::set_seed, &TreePlanner::seed);
  }
  ~TreePlanner() override { free_planner_data(); }

  void set_max_speed(double v) {
    system_params_.max_speed = v;
    clear();
  }
  double max_speed() const { return system_params_.max_speed; }
  void set_seed(unsigned s) {
    seed_ = s;
    clear();
  }
  unsigned seed() const { return seed_; }
  /// The planner of the current problem (null before the first solve and after clear()).
  const PlannerType* planner() const { return planner_.get(); }

  void clear() override {
    ob::Planner::clear();
    planner_.reset();
    reported_cost_ = std::numeric_limits<double>::infinity();
    free_planner_data();
  }

  ob::PlannerStatus solve(const ob::PlannerTerminationCondition& ptc) override {
    checkValidity();
    if (!planner_) {
      const ob::State* start = pis_.nextStart();
      if (!start) {
        OMPL_ERROR("%s: there is no valid start state", getName().c_str());
        return ob::PlannerStatus::INVALID_START;
      }
      const std::uint64_t seed =
          seed_ != 0 ? seed_ : static_cast<std::uint64_t>(rng_.uniformInt(1, 1 << 30));
      try {
        planner_ = build(
            make_problem<N, M, K>(si_control_, start, pdef_->getGoal(), system_params_), seed);
      } catch (const std::invalid_argument& e) {
        OMPL_ERROR("%s: %s", getName().c_str(), e.what());
        return ob::PlannerStatus::ABORT;
      }
    }
    Budget budget;
    budget.stop_when = [&] { return ptc() || tree().best_cost() < reported_cost_; };
    while (!ptc()) {
      const auto solution = planner_->solve(budget);
      if (!(solution.solved && solution.cost < reported_cost_)) continue;
      if (!report(solution, false)) return ob::PlannerStatus::CRASH;
      reported_cost_ = solution.cost;
      if (!specs_.optimizingPaths) break;
    }
    if (tree().has_solution()) {
      // Solved in an earlier call: the ProblemDefinition may have been cleared since.
      if (pdef_->getSolutionCount() == 0 &&
          !report(planner_->solve(Budget{.iterations = 0}), false))
        return ob::PlannerStatus::CRASH;
      return {true, false};
    }
    const auto solution = planner_->solve(Budget{.iterations = 0});
    if (!solution.approximate) return ob::PlannerStatus::TIMEOUT;
    if (!report(solution, true)) return ob::PlannerStatus::CRASH;
    return {true, true};
  }

  void getPlannerData(ob::PlannerData& data) const override {
    ob::Planner::getPlannerData(data);
    if (!planner_) return;
    const auto& system = tree().problem().system;
    const auto& nodes = tree().nodes();
    const double dt = system.time_step();
    // OMPL's vertices and edges point at states and controls the planner owns: ours are Eigen
    // vectors, so their OMPL copies live here until clear(), one per node.
    while (data_states_.size() < nodes.size()) {
      const auto& node = nodes[data_states_.size()];
      ob::State* s = si_->allocState();
      system.states().to_state(node.state, s);
      data_states_.push_back(s);
      oc::Control* c = nullptr;
      if (!node.edge.empty()) {
        c = si_control_->allocControl();
        system.to_control(node.edge.front().control, c);
      }
      data_controls_.push_back(c);
    }
    for (std::size_t i = 0; i < nodes.size(); ++i) {
      if (nodes[i].deleted) continue;
      const ob::PlannerDataVertex v(data_states_[i]);
      if (i == 0)
        data.addStartVertex(v);
      else if (tree().problem().in_goal(nodes[i].state))
        data.addGoalVertex(v);
      else
        data.addVertex(v);
    }
    for (std::size_t i = 1; i < nodes.size(); ++i) {
      if (nodes[i].deleted) continue;
      int steps = 0;
      for (const auto& seg : nodes[i].edge) steps += seg.steps;
      data.addEdge(ob::PlannerDataVertex(data_states_[static_cast<std::size_t>(nodes[i].parent)]),
                   ob::PlannerDataVertex(data_states_[i]),
                   oc::PlannerDataEdgeControl(data_controls_[i], steps * dt));
    }
  }

 protected:
  /// Our planner for `problem`, seeded with `seed`; called at the first solve() after clear().
  virtual std::unique_ptr<PlannerType> build(ProblemType problem, std::uint64_t seed) const = 0;
  RandomExpansionParams random_params() const {
    const double dt = si_control_->getPropagationStepSize();
    return {.min_duration = si_control_->getMinControlDuration() * dt,
            .max_duration = si_control_->getMaxControlDuration() * dt};
  }

 private:
  /// The tree planner (RogueTree holds one).
  const auto& tree() const {
    if constexpr (requires { planner_->planner(); })
      return planner_->planner();
    else
      return *planner_;
  }

  /// Adds the solution's plan to the ProblemDefinition as a PathControl; false (and an error)
  /// when its re-propagation failed, which would be a bug of ours or non-deterministic dynamics.
  template <class Solution>
  bool report(const Solution& solution, bool approximate) {
    if (!solution.valid) {
      OMPL_ERROR("%s: the plan failed its re-propagation (%s); not reported", getName().c_str(),
                 solution.validation_message.c_str());
      return false;
    }
    const auto& system = tree().problem().system;
    auto path = std::make_shared<oc::PathControl>(si_);
    ScratchState s(si_->getStateSpace());
    ScratchControl c(si_control_->getControlSpace());
    system.states().to_state(solution.trajectory.front(), s.get());
    path->append(s.get());
    std::size_t k = 0;
    for (const auto& seg : solution.plan) {
      k += static_cast<std::size_t>(seg.steps);
      system.states().to_state(solution.trajectory[k], s.get());
      system.to_control(seg.control, c.get());
      path->append(s.get(), c.get(), seg.steps * solution.time_step);
    }
    pdef_->addSolutionPath(path, approximate, approximate ? solution.goal_distance : 0.0,
                           getName());
    if (!approximate && pdef_->getIntermediateSolutionCallback()) {
      const auto& states = path->getStates();
      pdef_->getIntermediateSolutionCallback()(
          this, std::vector<const ob::State*>(states.begin(), states.end()),
          ob::Cost(solution.cost));
    }
    return true;
  }

  void free_planner_data() {
    for (ob::State* s : data_states_) si_->freeState(s);
    for (oc::Control* c : data_controls_)
      if (c) si_control_->freeControl(c);
    data_states_.clear();
    data_controls_.clear();
  }

  oc::SpaceInformationPtr si_control_;
  SystemParams system_params_;
  unsigned seed_ = 0;
  ::ompl::RNG rng_;
  std::unique_ptr<PlannerType> planner_;
  double reported_cost_ = std::numeric_limits<double>::infinity();
  mutable std::vector<ob::State*> data_states_;
  mutable std::vector<oc::Control*> data_controls_;
};

/// DIRT with the Random expansion (anytime, asymptotically optimal) as an OMPL planner.
template <int N, int M>
class Dirt : public TreePlanner<rogue::Dirt<OmplProblem<N, M>, propagator<ompl_check>>, N, M> {
  using Base = TreePlanner<rogue::Dirt<OmplProblem<N, M>, propagator<ompl_check>>, N, M>;

 public:
  explicit Dirt(const oc::SpaceInformationPtr& si) : Base(si, "rogue_DIRT", true) {
    this->template declareParam<int>("blossom", this, &Dirt::set_blossom, &Dirt::blossom, "1:1:20");
    this->template declareParam<bool>("pruning", this, &Dirt::set_pruning, &Dirt::pruning, "0,1");
  }
  void set_blossom(int k) {
    if (k < 1)
      throw ::ompl::Exception("rogue_DIRT: blossom must be >= 1, got " + std::to_string(k));
    params_.blossom = k;
    this->clear();
  }
  int blossom() const { return params_.blossom; }
  void set_pruning(bool on) {
    params_.pruning = on;
    this->clear();
  }
  bool pruning() const { return params_.pruning; }
  const DirtParams& algorithm_params() const { return params_; }

 protected:
  std::unique_ptr<typename Base::PlannerType> build(typename Base::ProblemType problem,
                                                    std::uint64_t seed) const override {
    return std::make_unique<typename Base::PlannerType>(
        std::move(problem), params_, RandomExpansion(this->random_params()), seed);
  }

 private:
  DirtParams params_;
};

/// RRT with the Random expansion as an OMPL planner; returns at its first exact solution.
template <int N, int M>
class Rrt : public TreePlanner<rogue::Rrt<OmplProblem<N, M>, propagator<ompl_check>>, N, M> {
  using Base = TreePlanner<rogue::Rrt<OmplProblem<N, M>, propagator<ompl_check>>, N, M>;

 public:
  explicit Rrt(const oc::SpaceInformationPtr& si) : Base(si, "rogue_RRT", false) {
    this->template declareParam<int>("blossom", this, &Rrt::set_blossom, &Rrt::blossom, "1:1:20");
    this->template declareParam<double>("goal_bias", this, &Rrt::set_goal_bias, &Rrt::goal_bias,
                                        "0.:.05:1.");
  }
  void set_blossom(int k) {
    if (k < 1) throw ::ompl::Exception("rogue_RRT: blossom must be >= 1, got " + std::to_string(k));
    params_.blossom = k;
    this->clear();
  }
  int blossom() const { return params_.blossom; }
  void set_goal_bias(double b) {
    if (!(b >= 0 && b <= 1))
      throw ::ompl::Exception("rogue_RRT: goal_bias must be in [0, 1], got " + std::to_string(b));
    params_.goal_bias = b;
    this->clear();
  }
  double goal_bias() const { return params_.goal_bias; }
  const RrtParams& algorithm_params() const { return params_; }

 protected:
  std::unique_ptr<typename Base::PlannerType> build(typename Base::ProblemType problem,
                                                    std::uint64_t seed) const override {
    return std::make_unique<typename Base::PlannerType>(
        std::move(problem), params_, RandomExpansion(this->random_params()), seed);
  }

 private:
  RrtParams params_;
};

}  // namespace rogue::ompl
