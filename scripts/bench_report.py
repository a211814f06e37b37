#!/usr/bin/env python3
"""Turns the log of scripts/bench.sh into bench/results.md (and prints it).

  bench_report.py LOG REPORT
  bench_report.py --model-ratios LOG     prints the RESULT lines of the new physics model against the previous one
  bench_report.py --obstacle-ratio LOG   prints the RESULT lines of the obstacle task against the obstacle-free one

LOG holds "RESULT key value unit" lines (a key repeated once per repetition: the report gives the median) and
"META key value" lines (machine, load, mode).
"""
import statistics
import sys
from collections import defaultdict


def load(path):
    results, units, meta = defaultdict(list), {}, {}
    with open(path) as f:
        for line in f:
            parts = line.split()
            if len(parts) >= 3 and parts[0] == "RESULT":
                try:
                    results[parts[1]].append(float(parts[2]))
                except ValueError:
                    continue
                units[parts[1]] = " ".join(parts[3:])
            elif len(parts) >= 2 and parts[0] == "META":
                meta[parts[1]] = " ".join(parts[2:])
    return results, units, meta


class Figures:
    def __init__(self, results):
        self.r = results

    def has(self, key):
        return key in self.r and self.r[key]

    def med(self, key):
        return statistics.median(self.r[key]) if self.has(key) else float("nan")

    def n(self, key):
        return len(self.r.get(key, []))

    def spread(self, key):
        """min-max of the repetitions, as a relative half-width (noise indicator)."""
        v = self.r.get(key, [])
        if len(v) < 2:
            return ""
        m = statistics.median(v)
        return f"±{50.0 * (max(v) - min(v)) / m:.0f} %" if m else ""


def fmt(x, digits=0):
    if x != x:  # NaN
        return "n/a"
    return f"{x:,.{digits}f}"


def model_ratio(results, terrain):
    """Environment steps per CPU-second of the default physics model over the previous one's on `terrain`: the
    median of the ratios of the rounds (each round runs both models back to back, so load affects both)."""
    new = results.get(f"{terrain}_env_cpu_steps_per_s", [])
    old = results.get(f"previous_{terrain}_env_cpu_steps_per_s", [])
    ratios = [a / b for a, b in zip(new, old) if b > 0]
    return statistics.median(ratios) if ratios else float("nan")


def round_ratio(results, numerator, denominator):
    """The median over the rounds of numerator / denominator (each round runs both back to back)."""
    ratios = [a / b for a, b in zip(results.get(numerator, []), results.get(denominator, [])) if b > 0]
    return statistics.median(ratios) if ratios else float("nan")


def obstacle_ratio(results):
    """Environment steps per CPU-second on mud with 6 random static obstacles over those without."""
    return round_ratio(results, "obstacles_env_cpu_steps_per_s", "free_env_cpu_steps_per_s")


def main():
    if len(sys.argv) == 3 and sys.argv[1] == "--obstacle-ratio":
        results = load(sys.argv[2])[0]
        print(f"RESULT obstacle_env_steps_per_s_ratio {obstacle_ratio(results):.3f} x")
        return
    if len(sys.argv) == 3 and sys.argv[1] == "--model-ratios":
        results = load(sys.argv[2])[0]
        for terrain in ("mud", "default"):
            print(f"RESULT env_steps_per_s_ratio_vs_previous_model_{terrain} {model_ratio(results, terrain):.3f} x")
        return
    log, out = sys.argv[1], sys.argv[2]
    results, units, meta = load(log)
    f = Figures(results)
    lines = []
    w = lines.append

    w("# snake_ddqn benchmark")
    w("")
    w("Written by `scripts/bench.sh`" + (f" `--{meta['mode']}`" if meta.get("mode") not in (None, "default") else "")
      + f"; every figure is the median of {meta.get('reps', '?')} repetitions (separate processes, interleaved), "
      "the spread column gives (max - min) / 2 / median.")
    w("")
    w(f"- CPU: {meta.get('cpu', '?')} ({meta.get('cpu_detail', '?')}), {meta.get('cores', '?')} cores; commit {meta.get('commit', '?')}, "
      f"{meta.get('date', '?')}")
    loads = ", ".join(f"{k[5:]} {v}" for k, v in meta.items() if k.startswith("load_"))
    w(f"- Load (/proc/loadavg, 1 min) at the start {meta.get('loadavg_start', '?')}, at the end "
      f"{meta.get('loadavg_end', '?')}; per section: {loads}. The machine is shared: a load above 1 means other "
      "work competed for the two cores and the wall-clock figures are low; the CPU-time figures are less affected.")
    w("")

    # 1. physics
    bare = f.med("bare_steps_per_s")
    world = f.med("world_steps_per_s")
    sim = f.med("simulator_steps_per_s")
    pyb = f.med("pybullet_steps_per_s")
    w("## 1. Physics: steps per second on the default terrain (the default model: 120 Hz, 5 solver iterations)")
    w("")
    w("The snake of config/snake.yaml driven through a fixed pseudo-random sequence of the three gaits (one per "
      "second of simulated time), from rest at the origin. The bare Bullet loop has no momentum correction, so it "
      "is compared with SnakeWorld without it (`bench/model_uncorrected.yaml`).")
    w("")
    w("| implementation | steps/s (wall) | spread | steps/s (CPU time) | real-time factor | relative to bare Bullet |")
    w("|---|---:|---:|---:|---:|---:|")
    for name, key in (("bare Bullet loop (`bench_bare_bullet`, no project code)", "bare"),
                      ("`SnakeWorld` (same targets: `bench_physics --mode world`)", "world"),
                      ("`SnakeWorld` without the momentum correction", "uncorrected_world"),
                      ("`SnakeSimulator::executeAction` (project gait generator)", "simulator"),
                      ("pybullet 3.2.7 (`scripts/bench_pybullet.py`)", "pybullet")):
        v = f.med(f"{key}_steps_per_s")
        w(f"| {name} | {fmt(v)} | {f.spread(key + '_steps_per_s')} | {fmt(f.med(key + '_cpu_steps_per_s'))} | "
          f"{fmt(f.med(key + '_rtf'))} | {fmt(v / bare, 2)} |")
    w("")
    uncorrected = f.med("uncorrected_world_steps_per_s")
    cpu_ratio = f.med("bare_cpu_steps_per_s") / f.med("uncorrected_world_cpu_steps_per_s")
    correction = f.med("uncorrected_world_cpu_steps_per_s") / f.med("world_cpu_steps_per_s")
    w(f"- Simulator overhead over bare Bullet: SnakeWorld without the correction {fmt(100.0 * (bare / uncorrected - 1.0), 1)} % "
      f"(wall), {fmt(100.0 * (cpu_ratio - 1.0), 1)} % (CPU time); the momentum correction costs "
      f"{fmt(100.0 * (correction - 1.0), 1)} % more (CPU time); SnakeSimulator {fmt(100.0 * (bare / sim - 1.0), 1)} % "
      "(its gait blending gives a slightly different trajectory, hence different contacts).")
    w(f"- Against pybullet: SnakeWorld is {fmt(world / pyb, 2)}x, bare Bullet {fmt(bare / pyb, 2)}x as fast. Both "
      "run the same Bullet algorithms; the remaining gap is pybullet's command layer and its compound collision "
      "shapes per link. Bullet's own step dominates both (profile: bench/README.md).")
    w("")
    w("Same physics? Head position [m] after 10 actions of one gait from the same start:")
    w("")
    w("| gait | bare Bullet | SnakeWorld without the correction | SnakeWorld | SnakeSimulator | pybullet |")
    w("|---|---|---|---|---|---|")
    same = True
    for g, name in enumerate(("rectilinear", "left_serpentine", "right_serpentine")):
        cells = []
        for key in ("bare", "uncorrected_world", "world", "simulator", "pybullet"):
            x, y = f.med(f"fid_g{g}_{key}_head_x"), f.med(f"fid_g{g}_{key}_head_y")
            cells.append(f"({fmt(x, 3)}, {fmt(y, 3)})")
        if (f.med(f"fid_g{g}_bare_head_x"), f.med(f"fid_g{g}_bare_head_y")) != (
                f.med(f"fid_g{g}_uncorrected_world_head_x"), f.med(f"fid_g{g}_uncorrected_world_head_y")):
            same = False
        w(f"| {name} | " + " | ".join(cells) + " |")
    w("")
    w("- bare Bullet and SnakeWorld without the correction: " + (
        "**identical** (the same world, bit for bit)." if same else
        "**differ**: the bare loop no longer builds SnakeWorld's world."))
    w("- SnakeWorld with the correction takes another path: it removes the momentum that Bullet's integration "
      "adds at every step (the frictionless drift of bench/physics_exploration.md), and small differences grow "
      "over 10 actions into the gaits' start-to-start scatter.")
    w("- SnakeSimulator blends gaits with the project's smoothstep schedule (the bare loop blends linearly), and "
      "pybullet differs in contact details (compound shapes, box margin 1 mm instead of 3 mm), so their paths "
      "differ within the gaits' scatter.")
    w("")

    # 2. environment
    w("## 2. Environment steps (`SnakeTask::step`: one action, all physics sub-steps, beta, state bin, reward)")
    w("")
    w("Both physics models in the same rounds: the default (120 Hz, momentum correction) and the previous one "
      "(`config/models/box_240hz.yaml`: 240 Hz, no correction).")
    w("")
    w("| terrain | model | env steps/s | spread | env steps per CPU-second | physics steps per action | "
      "physics steps/s inside | world rebuild at reset [ms] | ratio to the previous model (CPU time) |")
    w("|---|---|---:|---:|---:|---:|---:|---:|---:|")
    for t in ("default", "mud"):
        for label, p in (("default (box_120hz)", ""), ("previous (box_240hz)", "previous_")):
            k = p + t
            ratio = fmt(model_ratio(f.r, t), 2) + "x" if not p else ""
            w(f"| {t} | {label} | {fmt(f.med(k + '_env_steps_per_s'), 1)} | {f.spread(k + '_env_steps_per_s')} | "
              f"{fmt(f.med(k + '_env_cpu_steps_per_s'), 1)} | {fmt(f.med(k + '_env_physics_steps_per_action'))} | "
              f"{fmt(f.med(k + '_env_physics_steps_per_s'))} | {fmt(f.med(k + '_env_reset_ms'), 2)} | {ratio} |")
    w("")
    w("- The ratio is the median over the rounds of (default / previous) environment steps per CPU-second; the "
      "issue's target is at least 1.8x on both terrains (`RESULT env_steps_per_s_ratio_vs_previous_model_*`).")
    w("")
    if f.has("obstacles_env_cpu_steps_per_s"):
        w("### Obstacles: 6 random static obstacles and the range sensor against the obstacle-free task (mud)")
        w("")
        w("| task | env steps/s | spread | env steps per CPU-second | range scan (121 rays) per step |")
        w("|---|---:|---:|---:|---:|")
        for label, p in (("obstacle-free", "free_"), ("6 obstacles (`config/tasks/obstacles.yaml`)", "obstacles_")):
            share = f.med(p + "env_scan_share")
            w(f"| {label} | {fmt(f.med(p + 'env_steps_per_s'), 1)} | {f.spread(p + 'env_steps_per_s')} | "
              f"{fmt(f.med(p + 'env_cpu_steps_per_s'), 1)} | {fmt(100.0 * share, 2) + ' %' if share == share else ''} |")
        w("")
        w(f"- Steps per CPU-second with obstacles over without, median over the rounds: "
          f"{fmt(obstacle_ratio(f.r), 3)} (the issue's target: within 15 %, i.e. at least 0.85; random actions, so "
          "the two tasks run different episodes). The range scan's share is of a step's wall time (target: at most "
          "5 %).")
        w("")

    if f.has("camera_env_camera_share"):
        w("### Camera: one 160 x 120 frame per action (`config/camera_on.yaml`, mud)")
        w("")
        w("| task | frame [ms] | share of a step without the camera |")
        w("|---|---:|---:|")
        for label, p in (("paper's task", "camera_"), ("6 obstacles and the walls", "camera_obstacles_")):
            w(f"| {label} | {fmt(f.med(p + 'env_camera_ms'), 2)} | {fmt(100.0 * f.med(p + 'env_camera_share'), 1)} % |")
        w("")
        w("- A second frame of each step's view, timed apart (the renderer: bench/README.md); the issue's budget for a "
          "frame with its detection is 25 % of a mud step.")
        if f.has("camera_env_learned_frame_share"):
            w("")
            w("| paper's task, a frame with its detection | detection [ms] | render + detection, share of a step |")
            w("|---|---:|---:|")
            detectors = (("colour detector", "colour"), ("learned detector (models/goal_detector.pt)", "learned"))
            for label, key in detectors:
                w(f"| {label} | {fmt(f.med(f'camera_env_{key}_detect_ms'), 2)} | "
                  f"{fmt(100.0 * f.med(f'camera_env_{key}_frame_share'), 1)} % |")
        w("")

    # 3. DDQN
    py1 = f.med("python_t1_updates_per_s")
    w("## 3. Double-DQN updates, batch 64, Fig. 6 network")
    w("")
    w("| implementation | torch intra-op / OpenBLAS threads | updates/s | spread | updates per CPU-second | ms/update | "
      "GFLOP/s | vs PyTorch (1 thread) |")
    w("|---|---|---:|---:|---:|---:|---:|---:|")
    rows = (("agent (`DdqnAgent::trainStep`)", "agent_t1", "1 / 1"),
            ("agent", "agent_t2b1", "2 / 1"),
            ("agent", "agent_t1b2", "1 / 2"),
            ("agent (`training.threads: 2`)", "agent_t2", "2 / 2"),
            ("textbook update in libtorch (`--impl plain`)", "plain_t1", "1 / 1"),
            ("textbook update in PyTorch (`bench_ddqn_torch.py`)", "python_t1", "1 / 1"),
            ("textbook update in PyTorch", "python_t2", "2 / 2"))
    for name, key, threads in rows:
        if not f.has(key + "_updates_per_s"):
            continue
        v = f.med(key + "_updates_per_s")
        cpu = fmt(f.med(key + "_cpu_updates_per_s")) if f.has(key + "_cpu_updates_per_s") else "n/a"
        w(f"| {name} | {threads} | {fmt(v)} | {f.spread(key + '_updates_per_s')} | {cpu} | {fmt(1e3 / v, 2)} | "
          f"{fmt(f.med(key + '_gflops'), 1)} | {fmt(v / py1, 2)}x |")
    w("")
    w(f"- FLOPs of one update (textbook count, the same for every row): forward of one input F = 2 (C H W k^2 + "
      f"C H W hidden + hidden A) = 2 (23040 + 368640 + 192) = 783,744; update = B (F online on s + F online on s' + "
      f"F target on s' + 2 F backward) = 5 B F = {fmt(f.med('agent_t1_nominal_mflop'), 1)} MFLOP (exactly, the "
      "backward skips the conv layer's input gradient: 247.9 MFLOP). GFLOP/s = that / time.")
    w(f"- The agent executes much less: one conv row per input (the 6 rows are equal), each distinct bin once "
      f"({fmt(f.med('agent_t1_distinct_bins_per_batch'), 1)} of 64 on average here), the target net's Q of all "
      f"121 bins cached between syncs: about {fmt(f.med('agent_t1_executed_mflop'), 1)} MFLOP per update, i.e. "
      f"{fmt(f.med('agent_t1_executed_gflops'), 1)} GFLOP/s executed (the CPU does ~100 GFLOP/s in a large "
      "matrix product: at this size the update is bound by per-operator overhead, not arithmetic).")
    w(f"- The actor's greedy forward (`DdqnAgent::act`): {fmt(f.med('agent_t1_act_per_s'))} calls/s.")
    w("- Two threads do not help at this size, and with both thread pools at 2 (`training.threads: 2`, or "
      "PyTorch's default) OpenMP and OpenBLAS threads oversubscribe the two cores and spin against each "
      "other: more than ten times slower. Keep `threads: 1` and use the second core for physics.")
    w("")

    # 4. protocol
    w("## 4. The paper's protocol (662 training episodes on mud, then 5 terrains x 50 greedy episodes)")
    w("")
    w("Each run twice: with the Trainer's overlapped loop (`training.overlap_physics: true`, an option: the "
      "physics of step t+1 on a second thread during the gradient step of step t, the action chosen again "
      "after it and the step redone when it changed) and with the sequential loop, which also gives the split "
      "of the training time. Equal record hashes mean the two runs took the same actions with the same "
      "rewards, losses and Q-values at every step.")
    w("")
    for base, title in (("full", "full protocol"), ("short", "short run: 25 training episodes, 5 x 5 evaluation")):
        ovl, seq = base + "_", base + "_seq_"
        if not f.has(ovl + "train_wall_s"):
            if base == "full":
                w("Full run not measured in this report (run `scripts/bench.sh --full`).")
                w("")
            continue
        w(f"**{title}**")
        w("")
        w("| loop | protocol wall [s] | training wall [s] | training CPU [s] | env steps | physics work [s] | "
          "evaluation wall [s] (threads) | record hash |")
        w("|---|---:|---:|---:|---:|---:|---:|---|")
        for p, name in ((ovl, "overlapped"), (seq, "sequential (default)")):
            if not f.has(p + "train_wall_s"):
                continue
            w(f"| {name} | {fmt(f.med(p + 'protocol_wall_s'), 1)} | {fmt(f.med(p + 'train_wall_s'), 1)} | "
              f"{fmt(f.med(p + 'train_cpu_s'), 1)} | {fmt(f.med(p + 'train_env_steps'))} | "
              f"{fmt(f.med(p + 'train_physics_s'), 1)} | {fmt(f.med(p + 'eval_wall_s'), 1)} "
              f"({fmt(f.med(p + 'eval_threads'))}) | {int(f.med(p + 'train_record_hash')):013x} |")
        w("")
        if f.has(seq + "train_wall_s"):
            same = f.med(ovl + "train_record_hash") == f.med(seq + "train_record_hash")
            w(f"Overlapped vs sequential: {fmt(f.med(seq + 'protocol_wall_s') / f.med(ovl + 'protocol_wall_s'), 2)}x "
              f"on the whole protocol, {fmt(f.med(seq + 'train_wall_s') / f.med(ovl + 'train_wall_s'), 2)}x on "
              f"training; identical runs: {'yes' if same else 'NO (a bug: the loops must agree bit for bit)'}.")
        if f.has(ovl + "train_speculative_steps"):
            sp, rd = f.med(ovl + "train_speculative_steps"), f.med(ovl + "train_redone_steps")
            w(f" Of {fmt(sp)} steps started before their action was final, {fmt(rd)} "
              f"({fmt(100.0 * rd / sp if sp else 0.0, 2)} %) had to be redone (the gradient step changed the "
              "greedy action): the episode replayed from its seed, then the step.")
        w("")
        if f.has(seq + "train_learning_s"):
            tw = f.med(seq + "train_wall_s")
            w("| part of training (sequential loop) | wall [s] | share |")
            w("|---|---:|---:|")
            for part, key in (("physics (SnakeTask step + reset)", "train_physics_s"),
                              ("learning (replay push, gradient step, step log)", "train_learning_s"),
                              ("acting (greedy forward, epsilon)", "train_acting_s"),
                              ("rest (episode ends: checkpoints, CSV, target sync)", "train_rest_s")):
                v = f.med(seq + key)
                w(f"| {part} | {fmt(v, 1)} | {fmt(100.0 * v / tw, 1)} % |")
            w("")
        eff = ", ".join(f"{t} {fmt(100 * f.med(ovl + 'eval_efficiency_' + t))} %"
                        for t in ("concrete", "default", "metallic", "mud", "wooden")
                        if f.has(ovl + "eval_efficiency_" + t))
        w(f"Evaluation success rates (best.pt): {eff}. Peak resident memory "
          f"{fmt(f.med(ovl + 'protocol_rss_mb'))} MB.")
        w("")

    # 5. memory
    w("## 5. Resident memory over a long run")
    w("")
    w("Training on the real task with one physics step per action (so the run is learning-bound), replay "
      "capacity 30000, checkpoints and CSV logs as configured in ddqn.yaml.")
    w("")
    w("| environment steps | VmRSS [MB] |")
    w("|---:|---:|")
    marks = sorted(int(k.rsplit("_", 1)[1]) for k in results if k.startswith("soak_rss_mb_at_"))
    for m in marks:
        w(f"| {m:,} | {fmt(f.med(f'soak_rss_mb_at_{m}'), 1)} |")
    w(f"| {fmt(f.med('soak_steps'))} (end) | {fmt(f.med('soak_rss_mb_final'), 1)} |")
    w("")
    w(f"Growth over the second half of the run: {fmt(f.med('soak_rss_growth_mb_per_10k'), 2)} MB per 10k steps "
      "(n/a below 20k steps); "
      f"peak {fmt(f.med('soak_hwm_mb'), 1)} MB; {fmt(f.med('soak_wall_s'), 1)} s for the soak.")
    w("")

    # 6. robot controller
    if f.has("robot_controller_cpu_percent"):
        w("## 6. The robot controller's loop over ROS")
        w("")
        w("`snake_controller` driving the stand-in `snake_robot_sim` in wall-clock real time "
          "(robot_sim.launch mode:=real_time, the shipped model, mud), a command every physics step; CPU time of "
          "each process over the wall time of evaluation episodes (scripts/bench_robot_controller.py).")
        w("")
        w("| process | CPU [% of one core] |")
        w("|---|---:|")
        w(f"| snake_controller at {fmt(f.med('robot_command_rate_hz'))} commands/s | "
          f"{fmt(f.med('robot_controller_cpu_percent'), 2)} |")
        w(f"| snake_controller scaled to 100 commands/s | {fmt(f.med('robot_controller_cpu_percent_at_100hz'), 2)} |")
        w(f"| snake_robot_sim (the Bullet snake, for comparison) | {fmt(f.med('robot_stand_in_cpu_percent'), 2)} |")
        w("")

    # targets
    w("## Performance targets")
    w("")
    w("| target | measured | met |")
    w("|---|---|---|")
    a1 = f.med("agent_t1_updates_per_s")
    a1c = f.med("agent_t1_cpu_updates_per_s")
    w(f"| >= 400 DDQN updates/s on one thread | {fmt(a1)} wall, {fmt(a1c)} per CPU-second (load "
      f"{meta.get('load_ddqn', '?')}) | {'yes' if a1 >= 400 else ('on CPU time' if a1c >= 400 else 'no')} |")
    w(f"| several times the Python version | {fmt(a1 / py1, 2)}x PyTorch | {'yes' if a1 / py1 >= 2.5 else 'no'} |")
    ov = 100.0 * (bare / uncorrected - 1.0)
    w(f"| simulator overhead <= 10 % over bare Bullet (both without the momentum correction) | {fmt(ov, 1)} % (wall), "
      f"{fmt(100.0 * (cpu_ratio - 1.0), 1)} % (CPU) | {'yes' if ov <= 10 else 'no'} |")
    for t in ("mud", "default"):
        r = model_ratio(f.r, t)
        w(f"| environment steps/s on {t} >= 1.8x the previous physics model's | {fmt(r, 2)}x (CPU time, same rounds) | "
          f"{'yes' if r >= 1.8 else 'no'} |")
    w(f"| same physics >= 5x faster than pybullet | {fmt(world / pyb, 2)}x | {'yes' if world / pyb >= 5 else 'no'} |")
    if f.has("full_seq_protocol_wall_s") or f.has("full_protocol_wall_s"):
        # the default loop (sequential) when it was run, else the overlapped one
        pw = f.med("full_seq_protocol_wall_s" if f.has("full_seq_protocol_wall_s") else "full_protocol_wall_s")
        w(f"| full protocol of one seed <= 3 min wall | {fmt(pw / 60.0, 1)} min (load {meta.get('load_protocol_full', '?')}) | "
          f"{'yes' if pw <= 180 else 'no'} |")
    else:
        w("| full protocol of one seed <= 3 min wall | not run (`--full`) | - |")
    growth = f.med("soak_rss_growth_mb_per_10k")
    if growth == growth:
        w(f"| resident memory flat | {fmt(growth, 2)} MB / 10k steps after the replay is full | "
          f"{'yes' if abs(growth) < 1.0 else 'no'} |")
    else:
        w(f"| resident memory flat | soak of {fmt(f.med('soak_steps'))} steps: too short for a slope (20k+ "
          "steps; the default run soaks 100k) | - |")
    if f.has("robot_controller_cpu_percent_at_100hz"):
        c = f.med("robot_controller_cpu_percent_at_100hz")
        w(f"| the robot controller's loop <= 5 % of one core at 100 Hz commands | {fmt(c, 2)} % | "
          f"{'yes' if c <= 5.0 else 'no'} |")
    w("")

    text = "\n".join(lines) + "\n"
    with open(out, "w") as fo:
        fo.write(text)
    sys.stdout.write(text)


if __name__ == "__main__":
    main()
