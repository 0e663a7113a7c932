#pragma once
/// \file
/// `rogue baseline sac-her|h-sac-her|controller --scenario S`: the paper's learned baselines
/// (cli/baseline.hpp), trained in the scene and run on its queries.

#include "rogue/base/cxx20.hpp"  // first: a build below C++20 stops with one clear message

#include <CLI/CLI.hpp>

#include <cstdio>
#include <memory>
#include <string>

#include "rogue/cli/baseline.hpp"
#include "rogue/cli/commands/common.hpp"

namespace rogue::cli {

template <class L>
int baseline_run(BaselineOptions o) {
  stop_on_interrupt();
  o.cancel = &g_interrupted;
  const auto sc = load(o.scenario_name);
  const BaselineSummary s = baseline_command<L>(sc, o);
  if (s.interrupted) {
    std::fprintf(stderr,
                 "baseline: interrupted; checkpoint %s.ckpt (run the same command to "
                 "resume)\n",
                 o.out.c_str());
    return 130;
  }
  std::printf("%s on %s: %d of %d queries reached", o.kind.c_str(), sc.name.c_str(), s.reached,
              s.queries);
  const bool trained_here = o.kind != "controller" && o.load.empty();
  if (trained_here && s.best_success == 0)
    std::printf("; trained with %llu engine calls, never reached a query at an evaluation",
                static_cast<unsigned long long>(s.training_steps));
  else if (trained_here)
    std::printf(
        "; trained with %llu engine calls, best success %.0f%% first reached after %llu "
        "(%s)",
        static_cast<unsigned long long>(s.training_steps), 100 * s.best_success,
        static_cast<unsigned long long>(s.plateau_steps),
        s.still_improving ? "at the last evaluation: still improving at the cap"
                          : "stopped improving there");
  std::printf("\n");
  if (s.bugs) {
    std::fprintf(stderr,
                 "BUG: %d plans reached the goal in training's environment but failed "
                 "re-propagation\n",
                 s.bugs);
    return 3;
  }
  return 0;
}

/// Adds `baseline` to `app` for the robots of list L.
template <class L>
CLI::App* add_baseline(CLI::App& app, Commands& commands) {
  auto o = std::make_shared<BaselineOptions>();
  BaselineOptions& base_opt = *o;
  auto* baseline = app.add_subcommand(
      "baseline",
      "the paper's learned baselines: train a policy in the scene, then drive its "
      "queries with it alone (or, `controller`, the empty-world controller alone)");
  baseline->add_option("kind", base_opt.kind, std::string("baseline: ") + baseline_names())
      ->required()
      ->check(CLI::IsMember({"sac-her", "h-sac-her", "controller"}));
  baseline->add_option("--scenario", base_opt.scenario_name, "scenario (file or name)")->required();
  baseline->add_option("--out", base_opt.out,
                       "weights file to train (also <out>.ckpt while training, <out>.curve.csv)");
  baseline->add_option("--load", base_opt.load, "a trained weights file: run the queries only");
  baseline->add_option(
      "--controller", base_opt.controller,
      std::string("h-sac-her's low-level controller, and the one `controller` drives: ") +
          controller_names());
  baseline->add_option("--decisions", base_opt.decisions, "training decisions in all")
      ->check(whole_option(1));
  baseline
      ->add_option("--engine-calls", base_opt.engine_calls,
                   "stop training at this many engine calls too (0: no cap)")
      ->check(whole_option(0));
  baseline->add_option("--eval-every", base_opt.eval_every, "decisions between evaluations")
      ->check(whole_option(1));
  baseline->add_option("--hidden", base_opt.hidden, "hidden layer widths, e.g. 64,64")
      ->delimiter(',')
      ->check(whole_option(1, 4096));
  baseline->add_option("--seed", base_opt.seed, "random seed")->check(whole_option(0));
  baseline->add_option("--gamma", base_opt.gamma, "discount")
      ->check(number_option({.min = 0, .max = 0.9999}));
  baseline->add_option("--batch", base_opt.batch, "batch size")->check(whole_option(1, kIntMax));
  baseline
      ->add_option("--tmax", base_opt.tmax,
                   "s, longest episode and drive (default 6x the robot's T_max)")
      ->check(number_option(kPositive));
  baseline->add_option("--records", base_opt.records, "append the queries' run records (JSONL)");
  commands.add(baseline, [o] { return baseline_run<L>(*o); });
  return baseline;
}

}  // namespace rogue::cli
