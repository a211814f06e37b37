# The Double-DQN agent (snake_ddqn::AgentConfig, the paper's Table I) and a training run
# (snake_ddqn::TrainingConfig). Every key is validated; unknown keys are errors. Units in brackets.
agent:
  network:                      # Fig. 6: 1@6x121 -> conv 32 k2x2 s2 -> 32@3x60 -> 5760 -> 64 -> 3
    conv_channels: 32           # convolution kernels [1]
    kernel_size: 2              # square kernel [cells]
    stride: 2                   # square stride [cells]
    hidden_units: 64            # fully connected layer [1]
    hidden_activation: relu     # Table I (the only one implemented)
    output_activation: linear   # Table I (the only one implemented)
  optimizer: adam               # Table I (the only one implemented)
  learning_rate: 0.00025        # Table I alpha
  adam_beta1: 0.9               # not in the paper: the Keras/torch default
  adam_beta2: 0.999             # not in the paper: the Keras/torch default
  adam_epsilon: 1.0e-7          # not in the paper: the Keras default (the paper used Keras)
  gamma: 0.98                   # Table I discount factor, in [0, 1]
  epsilon_initial: 1.0          # Table I epsilon_i
  epsilon_final: 0.1            # Table I epsilon_f
  epsilon_decay_steps: 20000    # linear decay reaches epsilon_f at this environment step (Fig. 7) [steps]
  epsilon_update_every: 1       # Table I "update epsilon (in steps)" [steps]
  target_update_episodes: 25    # Table I target network update frequency [episodes]
  min_replay_size: 500          # Table I minimum replay memory size [transitions]
  replay_capacity: 30000        # Table I replay memory size [transitions]
  batch_size: 64                # Table I [transitions]
  gradient_steps_per_env_step: 1  # one gradient step per environment step
  target: double_dqn            # double_dqn (Eq. 7, the paper) | dqn (Eq. 6, for comparison)
  loss: mse                     # mse (squared TD error) | huber
  huber_delta: 1.0              # with loss: huber
  grad_clip_norm: 0.0           # max global gradient L2 norm; 0 = off
training:
  episodes: 662                 # the paper stopped at 662 episodes (32967 steps)
  max_total_steps: 0            # also stop after this many environment steps; 0 = no limit [steps]
  max_episode_steps: 100        # Table I maximum steps per episode (then "truncated") [steps]
  seed: 1                       # drives env resets, exploration, replay sampling and torch::manual_seed
  checkpoint_every: 25          # latest.pt every this many episodes and at the end [episodes]
  rolling_window: 50            # episodes in the reported rolling means [episodes]
  output_dir: results/train     # run directory: best.pt, latest.pt, episodes.csv, steps.csv
  step_log: true                # write steps.csv (one row per environment step)
  threads: 1                    # torch intra-op threads (1 reproduces a run exactly)
  interop_threads: 1            # torch inter-op threads (set once per process)
  overlap_physics: false        # true: next step's physics on a 2nd core during the gradient step, same results;
                                # 4% faster for one training alone, 3% slower for the main job's three
  model_selection: episode_reward  # best.pt: episode_reward (the paper: the highest training episode reward)
                                # | validation (the highest mean reward of greedy validation episodes)
  validation_every: 25          # with model_selection: validation, validate this often and after the last [episodes]
  validation_episodes: 20       # greedy episodes per validation, the same ones every time [episodes]
  validation_seed: 7            # their seeds (the evaluation's are 2021); with a terrain randomisation each
                                # validation episode's terrain is drawn from its seed
  demonstration_episodes: 0     # the first ones acted by `demonstrator` and learned from; never best.pt; 0: the
                                # paper (epsilon-greedy throughout); not with overlap_physics [episodes]
  demonstrator: heuristic       # heuristic (the 15-degree baseline) | avoider (the obstacle task's reactive one)
  init_weights: ""              # a warm start: a checkpoint or policy file whose online net starts both nets
                                # (Adam, epsilon, replay and counters fresh); "": the paper's drawn weights
