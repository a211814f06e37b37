cmake_minimum_required(VERSION 3.16)
project(snake_ddqn)

if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(SNAKE_DDQN_WARNINGS -Wall -Wextra -Werror)

option(SNAKE_DDQN_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
if(SNAKE_DDQN_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
  # Our libraries keep their copies of Bullet's and libtorch's inline functions (btVector3's operator* and the
  # like) to themselves: exported, they took the place of the libraries' own at run time, so that Bullet ran
  # instrumented -O1 maths, a third of test_gait_stalls' time (perf). Without them, the physics tests
  # take about 40% less CPU under the sanitizers.
  add_compile_options(-fvisibility-inlines-hidden)
  # GCC's -Wmaybe-uninitialized is unreliable under the sanitizers (false reports in libtorch's headers).
  list(APPEND SNAKE_DDQN_WARNINGS -Wno-maybe-uninitialized)
  # -O1, the optimisation the sanitizers' manuals advise: the instrumented -O3 build took most of CI's time
  # compiling. The same floating-point results (no fast-math, no FMA contraction on x86-64 without -march).
  set(CMAKE_CXX_FLAGS_RELEASE "-O1 -DNDEBUG")
endif()

find_package(catkin REQUIRED COMPONENTS
  roscpp
  image_transport
  roslib
  xmlrpcpp
  std_msgs
  geometry_msgs
  visualization_msgs
  sensor_msgs
  rosgraph_msgs
  std_srvs
  tf2_ros
  actionlib
  actionlib_msgs
  move_base_msgs
  nav_msgs
  trajectory_msgs
  message_generation
)
find_package(Bullet REQUIRED)
find_package(Eigen3 REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(Torch REQUIRED)

add_message_files(FILES
  TrainingProgress.msg
  EpisodeResult.msg
  SnakeState.msg
  RobotControllerStatus.msg
  EvaluationReport.msg
  GoalDetectionStamped.msg
)
add_service_files(FILES
  ResetEpisode.srv
)
generate_messages(DEPENDENCIES std_msgs geometry_msgs sensor_msgs)

# The exported headers include yaml-cpp (common), Bullet and Eigen (sim) and torch (agent): a package that
# uses them gets their include directories and libraries through these DEPENDS (<NAME>_INCLUDE_DIRS and
# <NAME>_LIBRARIES). TORCH_LIBRARIES holds an imported target and generator expressions, which catkin's
# exported config cannot carry: LIBTORCH_* name libtorch's directories and library files instead.
find_library(LIBTORCH_CPU_LIBRARY torch_cpu)
find_library(LIBTORCH_C10_LIBRARY c10)
set(LIBTORCH_INCLUDE_DIRS ${TORCH_INCLUDE_DIRS})
set(LIBTORCH_LIBRARIES ${TORCH_LIBRARY} ${LIBTORCH_CPU_LIBRARY} ${LIBTORCH_C10_LIBRARY})
catkin_package(
  INCLUDE_DIRS include
  LIBRARIES snake_ddqn_common snake_ddqn_sim snake_ddqn_rl snake_ddqn_agent snake_ddqn_urdf snake_ddqn_ros
    snake_ddqn_ros_robot
  CATKIN_DEPENDS roscpp image_transport roslib xmlrpcpp std_msgs geometry_msgs visualization_msgs sensor_msgs rosgraph_msgs std_srvs
    tf2_ros actionlib actionlib_msgs move_base_msgs nav_msgs trajectory_msgs message_runtime
  DEPENDS BULLET EIGEN3 YAML_CPP LIBTORCH
)

# ---------------------------------------------------------------------------------------------------------
# The layers, lowest first; a layer includes and links only those below it (docs/architecture.md).
# snake_ddqn_common: YAML config reading, CSV logs, seeded generators, the stop request. No ROS, no torch.
add_library(snake_ddqn_common
  src/common/config_reader.cpp
  src/common/cli.cpp
  src/common/csv_log.cpp
  src/common/atomic_file.cpp
  src/common/random_utils.cpp
  src/common/stop_signal.cpp
)
target_include_directories(snake_ddqn_common PUBLIC include)
target_link_libraries(snake_ddqn_common PUBLIC yaml-cpp)
target_compile_options(snake_ddqn_common PRIVATE ${SNAKE_DDQN_WARNINGS})

# snake_ddqn_sim: the Bullet snake, its gaits and terrains.
add_library(snake_ddqn_sim
  src/sim/snake_config.cpp
  src/sim/terrain.cpp
  src/sim/obstacle.cpp
  src/sim/obstacle_bodies.cpp
  src/sim/gait_generator.cpp
  src/sim/snake_world.cpp
  src/sim/momentum_correction.cpp
  src/sim/camera.cpp
  src/sim/camera_appearance.cpp
  src/sim/camera_renderer.cpp
  src/sim/world_camera.cpp
  src/sim/snake_simulator.cpp
  src/sim/lab_faults.cpp
)
target_include_directories(snake_ddqn_sim PUBLIC include ${BULLET_INCLUDE_DIRS} ${EIGEN3_INCLUDE_DIRS})
target_link_libraries(snake_ddqn_sim PUBLIC snake_ddqn_common ${BULLET_LIBRARIES})
target_compile_options(snake_ddqn_sim PRIVATE ${SNAKE_DDQN_WARNINGS})

# snake_ddqn_rl: torch-free, so that the physics and its tests build fast. Seven subjects, a folder each:
# task/ the paper's task (state, reward, evaluation, baselines), obstacles/ the obstacle task (layouts,
# reachability, range observation, reactive avoider), terrain/ terrain variation (randomisation, sweep),
# training/ training bookkeeping (Table I config, run config, replay, epsilon, run directory, logs),
# robot/ the robot controller, navigation/ the map and the global planner, perception/ goal detectors (these two
# below the task: sim and common only).
add_library(snake_ddqn_rl
  src/rl/task/observation.cpp
  src/rl/task/state_encoding.cpp
  src/rl/task/task_config.cpp
  src/rl/task/observation_builder.cpp
  src/rl/task/detection_channel.cpp
  src/rl/task/snake_task.cpp
  src/rl/task/evaluator.cpp
  src/rl/obstacles/obstacle_observation.cpp
  src/rl/obstacles/avoider_policy.cpp
  src/rl/obstacles/obstacle_layouts.cpp
  src/rl/obstacles/obstacle_layout_yaml.cpp
  src/rl/obstacles/obstacle_reachability.cpp
  src/rl/terrain/terrain_randomisation.cpp
  src/rl/terrain/terrain_sweep.cpp
  src/rl/training/agent_config.cpp
  src/rl/training/run_config.cpp
  src/rl/training/replay_memory.cpp
  src/rl/training/epsilon_schedule.cpp
  src/rl/training/training_log.cpp
  src/rl/training/run_directory.cpp
  src/rl/robot/pose_buffer.cpp
  src/rl/robot/joint_command.cpp
  src/rl/robot/robot_controller.cpp
  src/rl/navigation/navigation_config.cpp
  src/rl/navigation/occupancy_grid.cpp
  src/rl/navigation/map_file.cpp
  src/rl/navigation/global_planner.cpp
  src/rl/navigation/navigator.cpp
  src/rl/perception/goal_detector.cpp
  src/rl/perception/colour_goal_detector.cpp
  src/rl/perception/detector_dataset.cpp
  src/rl/perception/detector_scenes.cpp
  src/rl/perception/detector_accuracy.cpp
)
target_link_libraries(snake_ddqn_rl PUBLIC snake_ddqn_sim)
target_compile_options(snake_ddqn_rl PRIVATE ${SNAKE_DDQN_WARNINGS})

# snake_ddqn_agent: the libtorch Double-DQN (network, agent, checkpoints, trainer, greedy policy). Only
# these sources include torch/torch.h.
add_library(snake_ddqn_agent
  src/agent/network_shape.cpp
  src/agent/q_network.cpp
  src/agent/ddqn_agent.cpp
  src/agent/checkpoint.cpp
  src/agent/replay_archive.cpp
  src/agent/torch_threads.cpp
  src/agent/greedy_policy.cpp
  src/agent/policy_file.cpp
  src/agent/stepper.cpp
  src/agent/speculative_stepper.cpp
  src/agent/training_state.cpp
  src/agent/trainer.cpp
  src/agent/trainer_checkpoint.cpp
  src/agent/perception/learned_goal_detector.cpp
  src/agent/perception/task_goal_detector.cpp
)
target_include_directories(snake_ddqn_agent PUBLIC include ${TORCH_INCLUDE_DIRS})
target_link_libraries(snake_ddqn_agent PUBLIC snake_ddqn_rl ${TORCH_LIBRARIES} ${CMAKE_DL_LIBS})
target_compile_options(snake_ddqn_agent PRIVATE ${SNAKE_DDQN_WARNINGS})
# torch/torch.h parsed once for the library instead of once per source: its 12 sources took 4.3 CPU-minutes
# to compile, 2.4 with the precompiled header.
target_precompile_headers(snake_ddqn_agent PRIVATE <torch/torch.h>)
# The fused Adam loop vectorises only when sqrt need not set errno (a flag the precompiled header was not
# built with, so this source parses torch.h itself).
set_source_files_properties(src/agent/ddqn_agent.cpp PROPERTIES COMPILE_OPTIONS -fno-math-errno
                            SKIP_PRECOMPILE_HEADERS ON)
# The tests whose sources include torch/torch.h (through the agent's headers) share one more precompiled
# torch.h, built as they are compiled (-O0, no -fPIC, no export macro, which GCC's checks of a precompiled
# header require to match the library's): seven sources parsed it each, 15-20 s apiece.
# A precompiled header that several targets share (REUSE_FROM): an object library compiling an empty source with
# it, linked PRIVATE to the libraries whose usage requirements (definitions, include directories) its users have.
# file(CONFIGURE) rewrites the source only when its text changes: file(WRITE) at every configure (catkin_make with
# -D arguments configures again) made its object compile again, half a minute under the sanitizers.
function(snake_ddqn_shared_pch name header)
  file(CONFIGURE OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/${name}.cpp CONTENT "// the precompiled ${header} of ${name}\n")
  add_library(${name} OBJECT ${CMAKE_CURRENT_BINARY_DIR}/${name}.cpp)
  target_link_libraries(${name} PRIVATE ${ARGN})
  target_compile_options(${name} PRIVATE ${SNAKE_DDQN_WARNINGS})
  target_precompile_headers(${name} PRIVATE ${header})
endfunction()
snake_ddqn_shared_pch(snake_ddqn_torch_pch <torch/torch.h> ${TORCH_LIBRARIES})
# Marks a test for snake_ddqn_torch_pch; the other tests get the precompiled gtest.h (at the end of this file).
function(snake_ddqn_reuse_torch_pch target)
  target_precompile_headers(${target} REUSE_FROM snake_ddqn_torch_pch)
endfunction()

# ---------------------------------------------------------------------------------------------------------
# tools: programs over the layers (no ROS master needed).
add_executable(snake_probe src/tools/snake_probe.cpp)
target_link_libraries(snake_probe snake_ddqn_rl)
target_compile_definitions(snake_probe PRIVATE SNAKE_DDQN_CONFIG_DIR="${CMAKE_CURRENT_SOURCE_DIR}/config")
target_compile_options(snake_probe PRIVATE ${SNAKE_DDQN_WARNINGS})

# Gait tuning: speed and turning rate of every gait on every terrain, physics steps/s.
add_executable(gait_tuner src/tools/gait_tuner.cpp)
target_link_libraries(gait_tuner snake_ddqn_rl)
target_compile_options(gait_tuner PRIVATE ${SNAKE_DDQN_WARNINGS})
target_compile_definitions(gait_tuner PRIVATE SNAKE_DDQN_SOURCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}")

# ---------------------------------------------------------------------------------------------------------
# ROS layer: thin node classes over the core.
# snake_ddqn_ros: rosparam -> YAML -> the core's config structs, the display publishers and the two node
# classes; each node's main is a few lines. It needs the agent library (the Trainer, the greedy policy).
if(TARGET snake_ddqn_agent)
  # The URDF of the snake, from its model config alone: snake_urdf (which every launch file runs for
  # robot_description) links it without roscpp and libtorch, whose loading took 0.6 s of its 0.7 s of CPU.
  add_library(snake_ddqn_urdf src/ros/snake_urdf.cpp)
  target_link_libraries(snake_ddqn_urdf PUBLIC snake_ddqn_sim)
  target_compile_options(snake_ddqn_urdf PRIVATE ${SNAKE_DDQN_WARNINGS})
  add_library(snake_ddqn_ros
    src/ros/xmlrpc_yaml.cpp
    src/ros/node_params.cpp
    src/ros/private_params.cpp
    src/ros/wall_throttle.cpp
    src/ros/real_time_pacer.cpp
    src/ros/stop_signal.cpp
    src/ros/sim_clock.cpp
    src/ros/run_control.cpp
    src/ros/snake_display.cpp
    src/ros/navigation_messages.cpp
    src/ros/camera_messages.cpp
    src/ros/perception_messages.cpp
    src/ros/goal_detector_params.cpp
    src/ros/goal_detector_node.cpp
    src/ros/training_node.cpp
    src/ros/evaluation_node.cpp
    src/ros/node_policy.cpp
  )
  add_dependencies(snake_ddqn_ros ${PROJECT_NAME}_generate_messages_cpp)
  target_include_directories(snake_ddqn_ros PUBLIC include ${CATKIN_DEVEL_PREFIX}/${CATKIN_GLOBAL_INCLUDE_DESTINATION}
    ${catkin_INCLUDE_DIRS})
  target_link_libraries(snake_ddqn_ros PUBLIC snake_ddqn_agent snake_ddqn_urdf ${catkin_LIBRARIES})
  target_compile_definitions(snake_ddqn_ros PRIVATE SNAKE_DDQN_PACKAGE_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
  target_compile_options(snake_ddqn_ros PRIVATE ${SNAKE_DDQN_WARNINGS})

  add_executable(train_node src/ros/train_node.cpp)
  target_link_libraries(train_node snake_ddqn_ros)
  target_compile_options(train_node PRIVATE ${SNAKE_DDQN_WARNINGS})

  add_executable(evaluate_node src/ros/evaluate_node.cpp)
  target_link_libraries(evaluate_node snake_ddqn_ros)
  target_compile_options(evaluate_node PRIVATE ${SNAKE_DDQN_WARNINGS})

  # A policy driving a robot over ROS, and the simulator standing in for the robot: their own library, as no
  # gtest needs it (the rostests run the nodes), so the sanitizer workspace does not compile actionlib's
  # templates.
  add_library(snake_ddqn_ros_robot
    src/ros/robot/controller_node.cpp
    src/ros/robot/robot_sim_node.cpp
  )
  target_link_libraries(snake_ddqn_ros_robot PUBLIC snake_ddqn_ros)
  target_compile_options(snake_ddqn_ros_robot PRIVATE ${SNAKE_DDQN_WARNINGS})
  add_executable(snake_controller src/ros/robot/snake_controller_main.cpp)
  target_link_libraries(snake_controller snake_ddqn_ros_robot)
  target_compile_options(snake_controller PRIVATE ${SNAKE_DDQN_WARNINGS})
  add_executable(snake_robot_sim src/ros/robot/snake_robot_sim_main.cpp)
  target_link_libraries(snake_robot_sim snake_ddqn_ros_robot)
  target_compile_options(snake_robot_sim PRIVATE ${SNAKE_DDQN_WARNINGS})

  # The goal found in any camera's Image + CameraInfo and depth image, published as snake_ddqn/GoalDetection.
  add_executable(goal_detector_node src/ros/goal_detector_main.cpp)
  target_link_libraries(goal_detector_node snake_ddqn_ros)
  target_compile_options(goal_detector_node PRIVATE ${SNAKE_DDQN_WARNINGS})

  # Prints the snake's URDF for robot_description (the launch files run it).
  add_executable(snake_urdf src/ros/snake_urdf_main.cpp)
  target_link_libraries(snake_urdf snake_ddqn_urdf snake_ddqn_rl)
  target_compile_options(snake_urdf PRIVATE ${SNAKE_DDQN_WARNINGS})

  install(TARGETS snake_ddqn_urdf snake_ddqn_ros snake_ddqn_ros_robot train_node evaluate_node snake_urdf snake_controller snake_robot_sim
    goal_detector_node
    ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
    LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
    RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION}
  )
  # Prints the Table II of evaluate_all.launch.
  catkin_install_python(PROGRAMS nodes/evaluation_table.py DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
else()
  message(WARNING "snake_ddqn: no snake_ddqn_agent target, so train_node and evaluate_node are not built")
endif()

# ---------------------------------------------------------------------------------------------------------
# Figures of scripts/bench.sh. bench_bare_bullet is the reference loop: Bullet and yaml-cpp only, no project
# code. The others time the project's simulator, task, agent and the paper's protocol.
add_executable(bench_bare_bullet src/tools/bench_bare_bullet.cpp)
target_include_directories(bench_bare_bullet PRIVATE ${BULLET_INCLUDE_DIRS})
target_link_libraries(bench_bare_bullet ${BULLET_LIBRARIES} yaml-cpp)
target_compile_options(bench_bare_bullet PRIVATE ${SNAKE_DDQN_WARNINGS})

add_executable(bench_camera src/tools/bench_camera.cpp)
target_link_libraries(bench_camera snake_ddqn_rl)
target_compile_options(bench_camera PRIVATE ${SNAKE_DDQN_WARNINGS})

add_executable(bench_physics src/tools/bench_physics.cpp)
target_link_libraries(bench_physics snake_ddqn_agent)
target_compile_options(bench_physics PRIVATE ${SNAKE_DDQN_WARNINGS})

add_executable(bench_ddqn src/tools/bench_ddqn.cpp)
target_link_libraries(bench_ddqn snake_ddqn_agent)
target_compile_options(bench_ddqn PRIVATE ${SNAKE_DDQN_WARNINGS})

add_executable(bench_protocol src/tools/bench_protocol.cpp)
target_link_libraries(bench_protocol snake_ddqn_agent)
target_compile_options(bench_protocol PRIVATE ${SNAKE_DDQN_WARNINGS})

# ---------------------------------------------------------------------------------------------------------
# terrain_sweep: policies on a grid of terrains (scripts/terrain_sweep.sh).
add_executable(terrain_sweep src/tools/terrain_sweep.cpp)
target_link_libraries(terrain_sweep snake_ddqn_agent)
target_compile_definitions(terrain_sweep PRIVATE SNAKE_DDQN_SOURCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
target_compile_options(terrain_sweep PRIVATE ${SNAKE_DDQN_WARNINGS})

# snake_evaluate: evaluate_node's evaluation without ROS (many evaluations side by side).
add_executable(snake_evaluate src/tools/snake_evaluate.cpp)
target_link_libraries(snake_evaluate snake_ddqn_agent)
target_compile_definitions(snake_evaluate PRIVATE SNAKE_DDQN_CONFIG_DIR="${CMAKE_CURRENT_SOURCE_DIR}/config"
                                                  SNAKE_DDQN_MODELS_DIR="${CMAKE_CURRENT_SOURCE_DIR}/models")
target_compile_options(snake_evaluate PRIVATE ${SNAKE_DDQN_WARNINGS})

# snake_train: train_node's training without ROS (crash/kill tests, soak runs).
add_executable(snake_train src/tools/snake_train.cpp)
target_link_libraries(snake_train snake_ddqn_agent)
target_compile_definitions(snake_train PRIVATE SNAKE_DDQN_CONFIG_DIR="${CMAKE_CURRENT_SOURCE_DIR}/config")
target_compile_options(snake_train PRIVATE ${SNAKE_DDQN_WARNINGS})

# snake_export_policy: a training checkpoint's policy file (models/*.pt).
add_executable(snake_export_policy src/tools/snake_export_policy.cpp)
target_link_libraries(snake_export_policy snake_ddqn_agent)
target_compile_definitions(snake_export_policy PRIVATE SNAKE_DDQN_CONFIG_DIR="${CMAKE_CURRENT_SOURCE_DIR}/config")
target_compile_options(snake_export_policy PRIVATE ${SNAKE_DDQN_WARNINGS})

# The goal detectors' tools: data sets of rendered frames, the learned detector's training and the accuracy
# report of either detector (docs/vision.md).
add_executable(snake_detector_data src/tools/snake_detector_data.cpp)
target_link_libraries(snake_detector_data snake_ddqn_rl)
target_compile_options(snake_detector_data PRIVATE ${SNAKE_DDQN_WARNINGS})
add_executable(snake_detector_train src/tools/snake_detector_train.cpp)
target_link_libraries(snake_detector_train snake_ddqn_agent)
target_compile_options(snake_detector_train PRIVATE ${SNAKE_DDQN_WARNINGS})
add_executable(snake_detector_report src/tools/snake_detector_report.cpp)
target_link_libraries(snake_detector_report snake_ddqn_agent)
target_compile_options(snake_detector_report PRIVATE ${SNAKE_DDQN_WARNINGS})

# ---------------------------------------------------------------------------------------------------------
install(TARGETS snake_ddqn_common snake_ddqn_sim snake_ddqn_rl snake_ddqn_agent snake_probe terrain_sweep
  snake_export_policy snake_detector_data snake_detector_train snake_detector_report
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION}
)
install(DIRECTORY include/${PROJECT_NAME}/ DESTINATION ${CATKIN_PACKAGE_INCLUDE_DESTINATION})
# What the launch files and nodes read: the config, the launch files, the shipped policy (models/best.pt).
# From their real paths: in the workspace scripts/setup.sh makes, config/ ... are links into the repository,
# and an install would copy the links themselves.
foreach(share_dir config launch models)
  get_filename_component(share_source ${CMAKE_CURRENT_SOURCE_DIR}/${share_dir} REALPATH)
  install(DIRECTORY ${share_source}/ DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION}/${share_dir})
endforeach()
# catkin_package() installs package.xml as it finds it, there a link: replaced by a copy of the file.
get_filename_component(package_xml_source ${CMAKE_CURRENT_SOURCE_DIR}/package.xml REALPATH)
install(CODE "file(REMOVE \"\$ENV{DESTDIR}\${CMAKE_INSTALL_PREFIX}/${CATKIN_PACKAGE_SHARE_DESTINATION}/package.xml\")")
install(FILES ${package_xml_source} DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})

# ---------------------------------------------------------------------------------------------------------
if(CATKIN_ENABLE_TESTING)
  # The tests that do not share the precompiled torch.h share a precompiled gtest.h, compiled as they are (-O0):
  # it took about a second of each test source's 1.5-4 s. Two of them: the tests over the agent or the ROS layer
  # compile with libtorch's definitions (_GLIBCXX_USE_CXX11_ABI), which a precompiled header must match.
  snake_ddqn_shared_pch(snake_ddqn_gtest_pch <gtest/gtest.h> GTest::gtest)
  snake_ddqn_shared_pch(snake_ddqn_gtest_torch_pch <gtest/gtest.h> GTest::gtest ${TORCH_LIBRARIES})

  # Tests of the core run without a ROS master. SNAKE_DDQN_SOURCE_DIR lets them load the shipped config.
  set(SNAKE_DDQN_TEST_DEFS SNAKE_DDQN_SOURCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
  # A gtest (test/<name>.cpp) that runs the package's program `program` as a process: built after it, its path in
  # the macro `path_macro`; further arguments are libraries it links besides gtest_main.
  function(snake_ddqn_add_program_test name program path_macro)
    catkin_add_gtest(${name} test/${name}.cpp)
    target_link_libraries(${name} ${ARGN} GTest::gtest_main)
    add_dependencies(${name} ${program})
    target_compile_definitions(${name} PRIVATE ${SNAKE_DDQN_TEST_DEFS} ${path_macro}="$<TARGET_FILE:${program}>")
    target_compile_options(${name} PRIVATE ${SNAKE_DDQN_WARNINGS})
  endfunction()

  catkin_add_gtest(test_config_reader test/test_config_reader.cpp)
  target_link_libraries(test_config_reader snake_ddqn_rl)
  target_compile_definitions(test_config_reader PRIVATE ${SNAKE_DDQN_TEST_DEFS})

  catkin_add_gtest(test_configs test/test_configs.cpp)
  target_link_libraries(test_configs snake_ddqn_rl)
  target_compile_definitions(test_configs PRIVATE ${SNAKE_DDQN_TEST_DEFS})

  catkin_add_gtest(test_gait_generator test/test_gait_generator.cpp)
  target_link_libraries(test_gait_generator snake_ddqn_rl)
  target_compile_definitions(test_gait_generator PRIVATE ${SNAKE_DDQN_TEST_DEFS})

  catkin_add_gtest(test_snake_world test/test_snake_world.cpp)
  target_link_libraries(test_snake_world snake_ddqn_rl)
  target_compile_definitions(test_snake_world PRIVATE ${SNAKE_DDQN_TEST_DEFS})
  # Every gait from snake_probe's seeded start headings on every terrain, default and soft-servo model: no stall
  # but the one the default model is known for (docs/stall.md).
  catkin_add_gtest(test_gait_stalls test/test_gait_stalls.cpp)
  target_link_libraries(test_gait_stalls snake_ddqn_rl GTest::gtest_main)
  target_include_directories(test_gait_stalls PRIVATE src/tools)
  target_compile_definitions(test_gait_stalls PRIVATE ${SNAKE_DDQN_TEST_DEFS})
  target_compile_options(test_gait_stalls PRIVATE ${SNAKE_DDQN_WARNINGS})
  catkin_add_gtest(test_obstacle_world test/test_obstacle_world.cpp)
  target_link_libraries(test_obstacle_world snake_ddqn_sim GTest::gtest_main)
  target_compile_definitions(test_obstacle_world PRIVATE ${SNAKE_DDQN_TEST_DEFS})
  catkin_add_gtest(test_lab_faults test/test_lab_faults.cpp)
  target_link_libraries(test_lab_faults snake_ddqn_sim GTest::gtest_main)
  target_compile_options(test_lab_faults PRIVATE ${SNAKE_DDQN_WARNINGS})

  foreach(core_test test_state_encoding test_replay_memory test_agent_config test_snake_task test_run_directory
          test_training_log test_run_config test_cli test_terrain_sweep test_terrain_randomisation
          test_obstacle_observation test_obstacle_layouts test_layout_mixture test_obstacle_task
          test_observation_builder test_robot_controller test_occupancy_grid test_global_planner test_navigator test_camera
          test_goal_detector test_detector_dataset test_camera_sensing)
    catkin_add_gtest(${core_test} test/${core_test}.cpp)
    target_link_libraries(${core_test} snake_ddqn_rl GTest::gtest_main)
    target_compile_definitions(${core_test} PRIVATE ${SNAKE_DDQN_TEST_DEFS})
    target_compile_options(${core_test} PRIVATE ${SNAKE_DDQN_WARNINGS})
  endforeach()
  foreach(agent_test test_ddqn_agent test_checkpoint test_trainer test_trainer_overlap test_shipped_model
          test_reference_run test_learned_goal_detector)
    catkin_add_gtest(${agent_test} test/${agent_test}.cpp)
    target_link_libraries(${agent_test} snake_ddqn_agent GTest::gtest_main)
    target_compile_definitions(${agent_test} PRIVATE ${SNAKE_DDQN_TEST_DEFS})
    target_compile_options(${agent_test} PRIVATE ${SNAKE_DDQN_WARNINGS})
  endforeach()
  foreach(torch_test test_ddqn_agent test_checkpoint test_trainer test_trainer_overlap)
    snake_ddqn_reuse_torch_pch(${torch_test})
  endforeach()
  # The layers of the tree: no layer includes a higher one; ROS only in ros/, libtorch only in agent/.
  catkin_add_gtest(test_layers test/test_layers.cpp)
  target_link_libraries(test_layers GTest::gtest_main)
  target_compile_definitions(test_layers PRIVATE ${SNAKE_DDQN_TEST_DEFS})
  target_compile_options(test_layers PRIVATE ${SNAKE_DDQN_WARNINGS})

  # The documentation: every relative link resolves, the README stays a short guide.
  catkin_add_gtest(test_doc_links test/test_doc_links.cpp)
  target_link_libraries(test_doc_links GTest::gtest_main)
  target_compile_definitions(test_doc_links PRIVATE ${SNAKE_DDQN_TEST_DEFS})
  target_compile_options(test_doc_links PRIVATE ${SNAKE_DDQN_WARNINGS})

  catkin_add_gtest(test_evaluator test/test_evaluator.cpp)
  target_link_libraries(test_evaluator snake_ddqn_rl GTest::gtest_main)
  target_compile_options(test_evaluator PRIVATE ${SNAKE_DDQN_WARNINGS})

  if(TARGET snake_ddqn_ros)
    # rosparam (XmlRpc) -> YAML -> config structs, and the node parameters, without a master.
    catkin_add_gtest(test_xmlrpc_yaml test/test_xmlrpc_yaml.cpp)
    target_link_libraries(test_xmlrpc_yaml snake_ddqn_ros GTest::gtest_main)
    target_compile_definitions(test_xmlrpc_yaml PRIVATE ${SNAKE_DDQN_TEST_DEFS})
    target_compile_options(test_xmlrpc_yaml PRIVATE ${SNAKE_DDQN_WARNINGS})

    catkin_add_gtest(test_snake_urdf test/ros/test_snake_urdf.cpp)
    target_link_libraries(test_snake_urdf snake_ddqn_urdf GTest::gtest_main)
    target_compile_options(test_snake_urdf PRIVATE ${SNAKE_DDQN_WARNINGS})

    catkin_add_gtest(test_navigation_messages test/ros/test_navigation_messages.cpp)
    target_link_libraries(test_navigation_messages snake_ddqn_ros GTest::gtest_main)
    target_compile_options(test_navigation_messages PRIVATE ${SNAKE_DDQN_WARNINGS})
    catkin_add_gtest(test_camera_messages test/ros/test_camera_messages.cpp)
    target_link_libraries(test_camera_messages snake_ddqn_ros GTest::gtest_main)
    target_compile_options(test_camera_messages PRIVATE ${SNAKE_DDQN_WARNINGS})
    # Image + CameraInfo -> the detector's frame and camera, the detection message; the node's parameters and
    # its pairing of colour and depth by stamp.
    catkin_add_gtest(test_perception_messages test/ros/test_perception_messages.cpp)
    target_link_libraries(test_perception_messages snake_ddqn_ros GTest::gtest_main)
    target_compile_options(test_perception_messages PRIVATE ${SNAKE_DDQN_WARNINGS})
    catkin_add_gtest(test_goal_detector_node test/ros/test_goal_detector_node.cpp)
    target_link_libraries(test_goal_detector_node snake_ddqn_ros GTest::gtest_main)
    target_compile_definitions(test_goal_detector_node PRIVATE ${SNAKE_DDQN_TEST_DEFS})
    target_compile_options(test_goal_detector_node PRIVATE ${SNAKE_DDQN_WARNINGS})

    catkin_add_gtest(test_display_timing test/ros/test_display_timing.cpp)
    target_link_libraries(test_display_timing snake_ddqn_ros GTest::gtest_main)
    target_compile_options(test_display_timing PRIVATE ${SNAKE_DDQN_WARNINGS})

    # Node wiring with a master: each checker starts the node itself after subscribing (no lost messages).
    find_package(rostest REQUIRED)
    add_rostest(test/ros/train_node.test DEPENDENCIES train_node)
    add_rostest(test/ros/evaluate_node.test DEPENDENCIES train_node evaluate_node)
    add_rostest(test/ros/bad_params.test DEPENDENCIES train_node evaluate_node snake_controller)
    # The robot controller driving the stand-in over ROS: move_base, ~reset_episode, ~stop, cancel, emergency stop.
    add_rostest(test/ros/robot_sim.test DEPENDENCIES snake_controller snake_robot_sim snake_urdf snake_evaluate)
    add_rostest(test/ros/robot_sim_faults.test DEPENDENCIES snake_controller snake_robot_sim snake_urdf)
    add_rostest(test/ros/robot_nav.test DEPENDENCIES snake_controller snake_robot_sim snake_urdf snake_evaluate)
    # The shipped train.launch and evaluate.launch themselves, run by roslaunch.
    add_rostest(test/ros/launch_files.test DEPENDENCIES train_node evaluate_node snake_urdf)
    # /clock from the simulation (use_sim_time:=true), one clock source only.
    add_rostest(test/ros/sim_clock.test DEPENDENCIES evaluate_node snake_urdf)
    add_rostest(test/ros/camera.test DEPENDENCIES evaluate_node snake_urdf)
    # goal_detector_node on the simulated camera: a detection per frame, the true bearing and range.
    add_rostest(test/ros/goal_detector.test DEPENDENCIES evaluate_node snake_urdf goal_detector_node)
    # ~pause, ~save_checkpoint and the latched evaluation/summary.
    add_rostest(test/ros/run_control.test DEPENDENCIES train_node evaluate_node)
    # Every launch file parses, and its nodes and included files exist, with its defaults.
    find_package(roslaunch REQUIRED)
    foreach(launch_file train evaluate evaluate_all view goal_detector)
      roslaunch_add_file_check(launch/${launch_file}.launch DEPENDENCIES train_node evaluate_node snake_urdf
                               goal_detector_node)
    endforeach()
  endif()

  # snake_probe run as a process: exit status and the one message of every kind of bad input.
  snake_ddqn_add_program_test(test_probe_cli snake_probe SNAKE_PROBE_EXECUTABLE)
  # The terrain sweep tool and its plot script end to end on a small grid.
  snake_ddqn_add_program_test(test_terrain_sweep_cli terrain_sweep TERRAIN_SWEEP_EXECUTABLE)
  # The main job's Table II script: mean and spread over seeds, a missing evaluation fails.
  catkin_add_gtest(test_table2_script test/test_table2_script.cpp)
  target_link_libraries(test_table2_script GTest::gtest_main)
  target_compile_definitions(test_table2_script PRIVATE ${SNAKE_DDQN_TEST_DEFS})
  target_compile_options(test_table2_script PRIVATE ${SNAKE_DDQN_WARNINGS})
  # The scripts' Python unit tests: the main job's progress line (test/test_progress.py), the tests' summary
  # (test/test_count_test_results.py), the camera-sensing table and its fault overrides (with snake_evaluate), the
  # overrides files' merge (test/test_merge_yaml.py).
  snake_ddqn_add_program_test(test_python_checks snake_evaluate SNAKE_EVALUATE_EXECUTABLE)
  # snake_evaluate's ensemble of several --checkpoint files, as a process.
  snake_ddqn_add_program_test(test_snake_evaluate_cli snake_evaluate SNAKE_EVALUATE_EXECUTABLE)
  catkin_add_gtest(test_obstacle_table_script test/test_obstacle_table_script.cpp)
  target_link_libraries(test_obstacle_table_script GTest::gtest_main)
  target_compile_definitions(test_obstacle_table_script PRIVATE ${SNAKE_DDQN_TEST_DEFS})
  target_compile_options(test_obstacle_table_script PRIVATE ${SNAKE_DDQN_WARNINGS})
  # scripts/run.sh --machines: this machine as a remote <machine> over a throw-away sshd on the loopback address,
  # compared with a local run; a node killed there is re-run. And the machines file's validation. Not in the
  # sanitizer build: it tests scripts, and run.sh runs the nodes of the normal workspace.
  if(NOT SNAKE_DDQN_SANITIZE)
    # Mostly waiting (SSH, roslaunch, the watchdog): built with the tests but run by scripts/test.sh beside
    # run_tests rather than in its queue.
    catkin_add_executable_with_gtest(test_run_machines test/test_run_machines.cpp EXCLUDE_FROM_ALL)
    add_dependencies(tests test_run_machines)
    target_link_libraries(test_run_machines GTest::gtest_main)
    add_dependencies(test_run_machines train_node evaluate_node snake_urdf snake_probe snake_export_policy)
    target_compile_definitions(test_run_machines PRIVATE ${SNAKE_DDQN_TEST_DEFS}
      SNAKE_DDQN_DEVEL_DIR="${CATKIN_DEVEL_PREFIX}")
    target_compile_options(test_run_machines PRIVATE ${SNAKE_DDQN_WARNINGS})
  endif()
  # Policy files: export, load, the shipped models' greedy actions, snake_export_policy's exit status.
  snake_ddqn_add_program_test(test_policy_file snake_export_policy SNAKE_EXPORT_POLICY_EXECUTABLE snake_ddqn_agent)
  snake_ddqn_reuse_torch_pch(test_policy_file)
  # The trainer under faults: blow-ups, divergence, existing/locked/unwritable/full run directories, resume.
  catkin_add_gtest(test_trainer_faults test/test_trainer_faults.cpp)
  target_link_libraries(test_trainer_faults snake_ddqn_agent GTest::gtest_main)
  target_compile_definitions(test_trainer_faults PRIVATE ${SNAKE_DDQN_TEST_DEFS})
  target_compile_options(test_trainer_faults PRIVATE ${SNAKE_DDQN_WARNINGS})
  snake_ddqn_reuse_torch_pch(test_trainer_faults)
  # kill -9 of snake_train at random moments, 22 times in a row; SIGINT/SIGTERM; refusal without resume.
  snake_ddqn_add_program_test(test_crash_resume snake_train SNAKE_TRAIN_EXECUTABLE snake_ddqn_agent)
  # The inputs of the config fuzzer (scripts/fuzz_config.sh), seeds and found crashes, replayed.
  catkin_add_gtest(test_fuzz_corpus test/test_fuzz_corpus.cpp)
  target_link_libraries(test_fuzz_corpus snake_ddqn_rl GTest::gtest_main)
  target_include_directories(test_fuzz_corpus PRIVATE src/tools)
  target_compile_definitions(test_fuzz_corpus PRIVATE ${SNAKE_DDQN_TEST_DEFS})
  target_compile_options(test_fuzz_corpus PRIVATE ${SNAKE_DDQN_WARNINGS})
  if(TARGET snake_ddqn_ros)
    # Every launch file keeps its nodes on this machine unless the user sets an address.
    add_rostest(test/ros/launch_defaults.test)
  endif()
endif()

# The libraries compile as unity sources (eight of their .cpp files in one translation unit): their files share
# most headers (Bullet's, yaml-cpp's, roscpp's, libtorch's templates instantiated again in each), so the build
# took 785 s of CPU at -j2 without, 611 s with (agent 210 -> 124 s, rl 82 -> 41, ros 67 -> 30, sim 30 -> 15).
# Sources with options of their own (ddqn_agent.cpp, the -O0 ones below) stay apart, as CMake does by itself; so
# does the learned detector, whose network type in an anonymous namespace cannot be a member of its Impl in a
# unity file (GCC's -Wsubobject-linkage). A name in an anonymous namespace must be unique within its library.
set_source_files_properties(src/agent/perception/learned_goal_detector.cpp PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)
foreach(library snake_ddqn_common snake_ddqn_sim snake_ddqn_rl snake_ddqn_agent snake_ddqn_ros snake_ddqn_ros_robot)
  if(TARGET ${library})
    set_target_properties(${library} PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 8)
  endif()
endforeach()

# Optimisation where it pays for itself. The test programs compile at -O0 in every build: their sources are
# gtest's macros over hundreds of cases, 2.7 times slower to compile at -O3 (test_obstacle_task.cpp 7.6 s of CPU
# against 3.0 s), while the tests spend their time in the libraries (and in Bullet and libtorch), which keep the
# build's optimisation. The floating-point results are the same at every level (x86-64 without -march: SSE2, no
# FMA to contract into). The torch.h the tests share is precompiled at -O0 with them (a precompiled header must
# match its users' -O: __OPTIMIZE__ is one of its macros).
# The sanitizer build compiles every program at -O0 (test_doc_links.cpp 22 s at -O1, 10 s at -O0), and at -O1
# only the code the long tests spend their time in: the simulator, the task and the agent. The ROS layer (its
# gtests convert a few messages) and the sources that only read configuration or write files are -O0: their
# YAML field tables and roscpp's templates take about twice as long at -O1 under the sanitizers (snake_config.cpp
# 11.9 s of CPU against 5.5 s), and the sanitizers check more at -O0, not less.
get_property(snake_ddqn_targets DIRECTORY PROPERTY BUILDSYSTEM_TARGETS)
foreach(target ${snake_ddqn_targets})
  get_target_property(type ${target} TYPE)
  get_target_property(reused_pch ${target} PRECOMPILE_HEADERS_REUSE_FROM)
  if(type STREQUAL "EXECUTABLE" AND target MATCHES "^test_")
    # Every test shares a precompiled header; one that cannot be used is an error, not a silent slow parse.
    target_compile_options(${target} PRIVATE -Werror=invalid-pch)
  endif()
  if(type STREQUAL "EXECUTABLE" AND target MATCHES "^test_" AND NOT reused_pch)
    get_target_property(libraries ${target} LINK_LIBRARIES)
    if(libraries MATCHES "snake_ddqn_(agent|ros)")
      target_precompile_headers(${target} REUSE_FROM snake_ddqn_gtest_torch_pch)
    else()
      target_precompile_headers(${target} REUSE_FROM snake_ddqn_gtest_pch)
    endif()
  endif()
  if((type STREQUAL "EXECUTABLE" AND (SNAKE_DDQN_SANITIZE OR target MATCHES "^test_")) OR
     target MATCHES "^snake_ddqn_(torch|gtest|gtest_torch)_pch$" OR
     (SNAKE_DDQN_SANITIZE AND target MATCHES "^snake_ddqn_(common|urdf|ros|ros_robot)$"))
    target_compile_options(${target} PRIVATE -O0)
  endif()
endforeach()
if(SNAKE_DDQN_SANITIZE)
  set_source_files_properties(
    src/sim/snake_config.cpp src/sim/terrain.cpp src/sim/camera.cpp
    src/rl/task/task_config.cpp src/rl/training/run_config.cpp src/rl/training/agent_config.cpp
    src/rl/navigation/navigation_config.cpp src/rl/perception/detector_dataset.cpp
    src/rl/perception/detector_accuracy.cpp
    PROPERTIES COMPILE_OPTIONS -O0)
endif()
