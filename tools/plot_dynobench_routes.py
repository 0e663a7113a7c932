"""Routes and speed profiles of plans for one Dynobench problem, side by side: the problem's
boxes, start and goal, each plan's path (x, y), and its v and w against time. Plans are in
Dynobench's solution layout (what `rogue plan --plan-out` writes, and Dynobench's reference
solutions); each may carry a label after '='.

    tools/python.sh tools/plot_dynobench_routes.py examples/scenarios/dynobench/kink_0.yaml \
        docs/figures/dynobench_kink_routes.png \
        tests/data/dynobench/kink_0_idbastar_v0_solution_v0.yaml=iDb-A* out/run.yaml=ours
"""
import sys

import matplotlib
import yaml

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
from matplotlib.patches import Rectangle  # noqa: E402


def main(problem_path, figure, plans):
    problem = yaml.safe_load(open(problem_path))
    env = problem["environment"]
    fig, (route, speed, turn) = plt.subplots(1, 3, figsize=(15, 4.6),
                                            gridspec_kw={"width_ratios": [1.1, 1, 1]})
    for box in env["obstacles"]:
        (cx, cy), (w, h) = box["center"], box["size"]
        route.add_patch(Rectangle((cx - w / 2, cy - h / 2), w, h, color="0.75"))
    robot = problem["robots"][0]
    for point, marker in ((robot["start"], "o"), (robot["goal"], "*")):
        route.plot(point[0], point[1], marker, color="k", markersize=9)
    for k, arg in enumerate(plans):
        path, _, label = arg.partition("=")
        plan = yaml.safe_load(open(path))
        states = plan["states"]
        dt = 0.1  # Dynobench's unicycle2 step
        t = [dt * i for i in range(len(states))]
        name = f"{label or path} ({plan['cost']:.1f} s)"
        color = f"C{k}"
        route.plot([s[0] for s in states], [s[1] for s in states], color=color, label=name)
        speed.plot(t, [s[3] for s in states], color=color, label=name)
        turn.plot(t, [s[4] for s in states], color=color, label=name)
    route.set_xlim(env["min"][0], env["max"][0])
    route.set_ylim(env["min"][1], env["max"][1])
    route.set_aspect("equal")
    route.set_title(f"{problem.get('name', problem_path)}: routes", fontsize=10)
    route.legend(fontsize=7, loc="lower left")
    for ax, title in ((speed, "speed v, m/s"), (turn, "turn rate w, rad/s")):
        ax.set_title(title, fontsize=10)
        ax.set_xlabel("t, s")
        ax.grid(True, alpha=0.3)
    fig.tight_layout()
    fig.savefig(figure, dpi=100)
    print(f"wrote {figure}", file=sys.stderr)


if __name__ == "__main__":
    main(sys.argv[1], sys.argv[2], sys.argv[3:])
