#!/usr/bin/env python3
"""The table of a camera-sensing run (scripts/camera_sensing_results.sh): per row (a terrain of the paper task, or
a layout on a terrain of the obstacle task), the learned policy's success (mean over the seeds, each seed) and
mean steps of its successes, the same for the baselines fed the detected beta with the search rule, and the
comparison on the episodes that start with the goal out of view: their count, and the mean steps of the learned
policy and of the heuristic over the episodes both reached (each seed's episode paired with the heuristic's of
the same seed), with their ratio.

Reads RUN/seed_*/eval[/<layout>]/checkpoint/<terrain>_{summary,episodes,sensing}.csv and
RUN/baselines/eval[/<layout>]/<policy>/<terrain>_... (the layout of scripts/run.sh). A row a seed or a baseline
lacks is an error (exit 1), never averaged over fewer runs.

  make_camera_table.py --run DIR --task paper|obstacles [--terrains "..."] [--layouts "..."] [--maps "..."]
                       [--truth-csv FILE] [--out-md FILE] [--out-csv FILE]

--truth-csv: a table of scripts/make_obstacle_table.py (layout,terrain,policy,...,success_mean) of the policies
trained and evaluated with the simulator's beta on the same episodes: their success goes beside the camera's, per
row it has (a row it lacks stays empty).
"""
import argparse
import csv
import statistics
import sys
from pathlib import Path


def read_rows(path):
    if not path.is_file():
        raise FileNotFoundError(path)
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def episodes_with_sensing(directory, terrain):
    """{episode: (reached, steps, seen_at_start)} of one evaluation."""
    episodes = {int(e["episode"]): e for e in read_rows(directory / f"{terrain}_episodes.csv")}
    out = {}
    for s in read_rows(directory / f"{terrain}_sensing.csv"):
        e = episodes[int(s["episode"])]
        out[int(s["episode"])] = (e["reached_goal"] == "1", int(e["steps"]), s["seen_at_start"] == "1")
    return out


def success_and_steps(episodes):
    reached = [steps for ok, steps, _ in episodes.values() if ok]
    return len(reached) / len(episodes), (statistics.mean(reached) if reached else float("nan"))


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--run", type=Path, required=True)
    parser.add_argument("--task", choices=["paper", "obstacles"], default="paper")
    parser.add_argument("--terrains", default="")
    parser.add_argument("--layouts", default="random_static random_blocking")
    parser.add_argument("--maps", default="")
    parser.add_argument("--truth-csv", type=Path)
    parser.add_argument("--out-md", type=Path)
    parser.add_argument("--out-csv", type=Path)
    args = parser.parse_args()

    if args.task == "paper":
        rows = [("", t) for t in (args.terrains.split() or "concrete default metallic mud wooden".split())]
        baselines = ["heuristic"]
    else:
        terrains = args.terrains.split() or ["mud"]
        rows = [(layout, t) for layout in args.layouts.split() for t in terrains]
        rows += [(m, "mud") for m in args.maps.split()]
        baselines = ["heuristic", "avoider"]
    truth = {}
    if args.truth_csv:
        for t in read_rows(args.truth_csv):
            truth[(t["layout"], t["terrain"], t["policy"])] = float(t["success_mean"])
    seeds = sorted(p.name for p in args.run.glob("seed_*"))
    if not seeds:
        print(f"make_camera_table.py: no seed_* in {args.run}", file=sys.stderr)
        return 1

    table = []
    try:
        for layout, terrain in rows:
            sub = f"eval/{layout}" if layout else "eval"
            learned = [episodes_with_sensing(args.run / seed / sub / "checkpoint", terrain) for seed in seeds]
            base = {p: episodes_with_sensing(args.run / "baselines" / sub / p, terrain) for p in baselines}
            record = {"layout": layout or "-", "terrain": terrain, "seeds": len(seeds)}
            per_seed = [success_and_steps(e) for e in learned]
            record["learned_success"] = statistics.mean(s for s, _ in per_seed)
            record["learned_success_per_seed"] = " ".join(f"{s:.2f}" for s, _ in per_seed)
            reached_steps = [st for e in learned for ok, st, _ in e.values() if ok]
            record["learned_steps"] = statistics.mean(reached_steps) if reached_steps else float("nan")
            for p in baselines:
                record[f"{p}_success"], record[f"{p}_steps"] = success_and_steps(base[p])
            if args.truth_csv:
                for p in ["checkpoint"] + baselines:
                    record[f"truth_{p}_success"] = truth.get((layout or "-", terrain, p), float("nan"))
            heuristic = base["heuristic"]
            unseen = [i for i, (_, _, seen) in heuristic.items() if not seen]
            for e in learned:
                if [i for i, (_, _, seen) in e.items() if not seen] != unseen:
                    raise ValueError(f"{layout or '-'} / {terrain}: the policies' episodes start differently in view")
            record["episodes"] = len(heuristic)
            record["out_of_view_episodes"] = len(unseen)
            pairs = [(e[i][1], heuristic[i][1]) for e in learned for i in unseen if e[i][0] and heuristic[i][0]]
            record["out_of_view_pairs"] = len(pairs)
            record["out_of_view_learned_steps"] = statistics.mean(a for a, _ in pairs) if pairs else float("nan")
            record["out_of_view_heuristic_steps"] = statistics.mean(b for _, b in pairs) if pairs else float("nan")
            record["out_of_view_ratio"] = (record["out_of_view_learned_steps"] / record["out_of_view_heuristic_steps"]
                                           if pairs else float("nan"))
            table.append(record)
    except (FileNotFoundError, KeyError, ValueError) as e:
        print(f"make_camera_table.py: {e}", file=sys.stderr)
        return 1

    if args.out_csv:
        with open(args.out_csv, "w", newline="") as f:
            writer = csv.DictWriter(f, fieldnames=list(table[0]))
            writer.writeheader()
            for r in table:
                writer.writerow({k: (f"{v:.4f}" if isinstance(v, float) else v) for k, v in r.items()})
    header = ["layout", "terrain", "learned (seeds)", "steps"] + [f"{p} (search)" for p in baselines]
    header += ["out of view at start", "learned steps / heuristic steps there"]
    if args.truth_csv:
        header += ["simulator's beta: " + " / ".join(["learned"] + baselines)]
    lines = ["| " + " | ".join(header) + " |", "|" + "---|" * len(header)]
    for r in table:
        per_seed = " / ".join(str(round(100 * float(x))) for x in r["learned_success_per_seed"].split())
        cells = [r["layout"], r["terrain"], f"{100 * r['learned_success']:.0f}% ({per_seed})",
                 f"{r['learned_steps']:.1f}"]
        cells += [f"{100 * r[f'{p}_success']:.0f}% [{r[f'{p}_steps']:.1f}]" for p in baselines]
        cells += [f"{r['out_of_view_episodes']} of {r['episodes']}",
                  f"{r['out_of_view_learned_steps']:.1f} / {r['out_of_view_heuristic_steps']:.1f} = "
                  f"{r['out_of_view_ratio']:.2f} ({r['out_of_view_pairs']} pairs)"]
        if args.truth_csv:
            cells.append(" / ".join("" if r[f"truth_{p}_success"] != r[f"truth_{p}_success"]
                                    else f"{100 * r[f'truth_{p}_success']:.0f}%" for p in ["checkpoint"] + baselines))
        lines.append("| " + " | ".join(cells) + " |")
    text = "\n".join(lines) + "\n"
    if args.out_md:
        args.out_md.write_text(text)
    print(text, end="")
    return 0


if __name__ == "__main__":
    sys.exit(main())
