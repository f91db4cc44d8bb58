// SimNode: the domino_sim ROS node, a thin adapter over core::EpisodeRunner (pacing, output
// schedule, wave end and restarts live there, ROS-free and tested without a master). The node
// ticks the runner from a WallTimer, maps simulated time to ROS time (EpisodeClock, /clock),
// turns services and dynamic_reconfigure into runner calls, and hands what the runner emits to
// one publisher per output (TF, markers, contact events, wave state, bag).
#pragma once

#include <diagnostic_updater/diagnostic_updater.h>
#include <dynamic_reconfigure/server.h>
#include <ros/ros.h>
#include <std_srvs/SetBool.h>
#include <std_srvs/Trigger.h>

#include <boost/thread/recursive_mutex.hpp>
#include <memory>
#include <string>

#include <geometry_msgs/PointStamped.h>

#include "domino_sim/PushDomino.h"
#include "domino_sim/Restart.h"
#include "domino_sim/Step.h"
#include "domino_sim/WaveConfig.h"
#include "domino_sim/WaveState.h"
#include "domino_sim/core/episode_runner.h"
#include "domino_sim/core/world.h"
#include "domino_sim/ros_bridge/bag_recorder.h"
#include "domino_sim/ros_bridge/contact_publisher.h"
#include "domino_sim/ros_bridge/episode_clock.h"
#include "domino_sim/ros_bridge/marker_publisher.h"
#include "domino_sim/ros_bridge/params.h"
#include "domino_sim/ros_bridge/tf_publisher.h"

namespace domino_sim {
namespace ros_bridge {

class SimNode : private core::RunnerSink {
 public:
  SimNode(ros::NodeHandle nh, ros::NodeHandle pnh);
  ~SimNode() override;
  /// A signal asked the node to stop (safe to call from a signal handler): the next tick
  /// closes the bag, restores the parameters and shuts down.
  static void requestStopFromSignal();

 private:
  // what the runner emits
  void onEpisode(const core::World& w, std::uint32_t episode) override;
  void onEvents(const core::World& w) override;
  void onFrame(const core::World& w, bool refresh_all) override;
  void onState(const core::World& w) override;
  void onFinished(const core::World& w, core::WaveEnd e) override;
  void onError(const core::World& w) override;
  void onBehind(bool behind) override;

  void tick(const ros::WallTimerEvent&);
  void publishState();
  std::string describe() const;
  /// The typed fields of a restart request (0 or empty keeps the current value); "" or the error.
  std::string restartFields(const Restart::Request& req, std::vector<core::ParamAssignment>* kv) const;

  bool onRestart(Restart::Request& req, Restart::Response& res);
  bool onPause(std_srvs::Trigger::Request&, std_srvs::Trigger::Response& res);
  bool onResume(std_srvs::Trigger::Request&, std_srvs::Trigger::Response& res);
  bool onStep(Step::Request& req, Step::Response& res);
  bool onPush(std_srvs::Trigger::Request&, std_srvs::Trigger::Response& res);
  bool onPushDomino(PushDomino::Request& req, PushDomino::Response& res);
  /// rviz's "Publish Point": push the domino nearest the point along its own row direction
  void onClickedPoint(const geometry_msgs::PointStamped& p);
  bool onRecord(std_srvs::SetBool::Request& req, std_srvs::SetBool::Response& res);
  void onReconfigure(WaveConfig& c, uint32_t level);
  WaveConfig currentConfig() const;
  void diagnose(diagnostic_updater::DiagnosticStatusWrapper& s);
  std::string startRecording();
  /// Close the bag, restore the parameters, then ros::shutdown() (signals, shutdown_on_finish).
  void requestShutdown(const char* why);
  /// Put the private parameters that dynamic_reconfigure wrote back as they were at start-up.
  void restoreParams();

  ros::NodeHandle nh_, pnh_;
  NodeOptions opt_;
  std::vector<std::string> param_errors_;  ///< bad parameters found at start-up
  std::vector<std::string> param_warnings_;  ///< retired parameters found at start-up
  std::vector<std::pair<std::string, XmlRpc::XmlRpcValue>> params_at_start_;
  std::vector<std::string> reconfigure_keys_;  ///< the keys the reconfigure server writes
  std::string last_refusal_;  ///< the latest refused reconfigure or restart ("" after a success)
  EpisodeClock clock_;
  BagRecorder bag_;
  TfPublisher tf_;
  MarkerPublisher markers_;
  ContactPublisher contacts_;
  std::unique_ptr<core::EpisodeRunner> runner_;
  ros::Publisher clock_pub_, state_pub_;
  ros::ServiceServer srv_restart_, srv_pause_, srv_resume_, srv_step_, srv_push_, srv_record_;
  ros::ServiceServer srv_push_domino_;
  ros::Subscriber clicked_sub_;
  ros::WallTimer timer_;
  boost::recursive_mutex dr_mutex_;
  std::unique_ptr<dynamic_reconfigure::Server<WaveConfig>> dr_;
  bool dr_initialized_ = false;
  diagnostic_updater::Updater diag_;
};

}  // namespace ros_bridge
}  // namespace domino_sim
