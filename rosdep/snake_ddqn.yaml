# rosdep keys of snake_ddqn that rosdistro's base.yaml lacks (bullet, eigen, yaml-cpp, python3-matplotlib
# are standard keys). Register once (README: ROS users):
#   echo "yaml file://$PWD/rosdep/snake_ddqn.yaml" | sudo tee /etc/ros/rosdep/sources.list.d/30-snake_ddqn.list
#   rosdep update
libtorch-dev:
  debian: [libtorch-dev]
  ubuntu: [libtorch-dev]
