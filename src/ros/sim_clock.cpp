#include "snake_ddqn/ros/sim_clock.h"

#include <rosgraph_msgs/Clock.h>
#include <xmlrpcpp/XmlRpcValue.h>

#include <string>
#include <vector>

#include "snake_ddqn/common/config_reader.h"

namespace snake_ddqn
{
namespace
{
/// The nodes that publish `topic`, from the master's system state (empty if the master cannot say).
std::vector<std::string> publishersOf(const std::string& topic)
{
  XmlRpc::XmlRpcValue args;
  XmlRpc::XmlRpcValue result;
  XmlRpc::XmlRpcValue payload;
  args[0] = ros::this_node::getName();
  std::vector<std::string> nodes;
  if (!ros::master::execute("getSystemState", args, result, payload, true))
    return nodes;
  XmlRpc::XmlRpcValue& publishers = payload[0];
  for (int i = 0; i < publishers.size(); ++i)
  {
    if (static_cast<std::string>(publishers[i][0]) != topic)
      continue;
    for (int k = 0; k < publishers[i][1].size(); ++k)
      nodes.push_back(static_cast<std::string>(publishers[i][1][k]));
  }
  return nodes;
}
}  // namespace

SimClock::SimClock(bool publish) : publish_(publish)
{
  if (!publish_)
    return;
  ros::NodeHandle nh;
  clock_pub_ = nh.advertise<rosgraph_msgs::Clock>("/clock", 10);
  // Registered first, checked after: of two nodes that start together at least the later one sees both.
  std::string others;
  for (const std::string& node : publishersOf("/clock"))
    if (node != ros::this_node::getName())
      others += (others.empty() ? "" : ", ") + node;
  if (!others.empty())
  {
    clock_pub_.shutdown();
    throw ConfigError("rosparam " + ros::names::resolve("~publish_clock") + ": true, but " + others +
                      " already publishes /clock: expected one clock source only (set ~publish_clock false on all "
                      "nodes but one; evaluate_all.launch: clock_terrain)");
  }
}

void SimClock::advance(double dt_s)
{
  seconds_ += dt_s;
  if (!publish_)
    return;
  rosgraph_msgs::Clock clock;
  clock.clock = ros::Time(seconds_);
  clock_pub_.publish(clock);
}

ros::Time SimClock::stamp() const
{
  return publish_ ? ros::Time(seconds_) : ros::Time::now();
}

}  // namespace snake_ddqn
