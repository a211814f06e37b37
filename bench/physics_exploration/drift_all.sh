#!/bin/bash
# All figures of part 1 (physics_exploration.md): bench/physics_exploration/drift.py per variant.
cd "$(dirname "$0")/../.."
D=bench/physics_exploration/drift.py
$D today
$D no_ground_no_gravity ground=0 gravity=0
$D ground_no_gravity gravity=0
$D motors_off torque=0
$D rate480 rate=480
$D rate960 rate=960
$D rate180 rate=180
$D rate150 rate=150
$D rate120 rate=120
$D no_feed_forward ff=0
$D torque_25Nm torque=25
$D base_head base=0
$D split_impulse_off split=0
$D warmstart_off warm=0
$D erp2_0.1 erp2=0.1
$D friction_dirs1 dirs=1
$D gyro_off gyro=0
$D iters50 iters=50
$D capsule shape=capsule
$D sphere shape=sphere
$D fix_position comfix=1
$D fix_linear comfix=2
$D fix_lin+ang comfix=6
$D fix_all comfix=7
$D fix_all_rate180 comfix=7 rate=180
$D fix_all_rate150 comfix=7 rate=150
$D fix_all_rate120 comfix=7 rate=120
$D fix_all_rate120_boxone comfix=7 rate=120 shape=boxone
GAITS=left_serpentine
export GAITS
for r in 240 480 960 1920 3840; do $D floating_rate$r ground=0 gravity=0 rate=$r; done
$D floating_fix_all_rate240 ground=0 gravity=0 comfix=7
$D floating_fix_all_rate120 ground=0 gravity=0 comfix=7 rate=120
