// SimNode: the domino_sim ROS node, a thin adapter over core::World. It paces the DEM on the
// wall clock (a WallTimer), maps simulated time to ROS time (EpisodeClock, /clock), and hands
// the state to one publisher per output (TF, markers, contact events, wave state, bag).
#pragma once

#include <diagnostic_updater/diagnostic_updater.h>
#include <dynamic_reconfigure/server.h>
#include <ros/ros.h>
#include <std_srvs/SetBool.h>
#include <std_srvs/Trigger.h>

#include <boost/thread/recursive_mutex.hpp>
#include <memory>
#include <string>

#include "domino_sim/Restart.h"
#include "domino_sim/Step.h"
#include "domino_sim/WaveConfig.h"
#include "domino_sim/WaveState.h"
#include "domino_sim/core/world.h"
#include "domino_sim/ros_bridge/bag_recorder.h"
#include "domino_sim/ros_bridge/contact_publisher.h"
#include "domino_sim/ros_bridge/episode_clock.h"
#include "domino_sim/ros_bridge/marker_publisher.h"
#include "domino_sim/ros_bridge/params.h"
#include "domino_sim/ros_bridge/tf_publisher.h"

namespace domino_sim {
namespace ros_bridge {

class SimNode {
 public:
  SimNode(ros::NodeHandle nh, ros::NodeHandle pnh);

 private:
  /// Build a new World from cfg and make it the running episode. On failure (*err set)
  /// the running scene is untouched.
  bool startEpisode(const core::SimConfig& cfg, std::string* err);
  void tick(const ros::WallTimerEvent&);
  /// Step towards target (sim s) until the wall deadline, publishing on the way.
  void advance(double target, const ros::WallTime& deadline);
  void publishFrame(bool refresh_all);
  void publishState();
  void drainEvents();
  void checkFinished();
  void reanchor();
  std::string status() const;
  /// Apply changed scene fields to a copy of the running config; "" or the error.
  std::string applyRestart(const Restart::Request& req, core::SimConfig* cfg) const;
  core::SimConfig sceneConfigFor(const core::SimConfig& cfg) const;

  bool onRestart(Restart::Request& req, Restart::Response& res);
  bool onPause(std_srvs::Trigger::Request&, std_srvs::Trigger::Response& res);
  bool onResume(std_srvs::Trigger::Request&, std_srvs::Trigger::Response& res);
  bool onStep(Step::Request& req, Step::Response& res);
  bool onPush(std_srvs::Trigger::Request&, std_srvs::Trigger::Response& res);
  bool onRecord(std_srvs::SetBool::Request& req, std_srvs::SetBool::Response& res);
  void onReconfigure(WaveConfig& c, uint32_t level);
  WaveConfig currentConfig() const;
  void diagnose(diagnostic_updater::DiagnosticStatusWrapper& s);
  std::string startRecording();

  ros::NodeHandle nh_, pnh_;
  core::SimConfig cfg_;  ///< the running episode's configuration
  NodeOptions opt_;
  std::vector<std::string> param_errors_;  ///< bad parameters found at start-up
  std::vector<std::string> param_warnings_;  ///< retired parameters found at start-up
  std::unique_ptr<core::World> world_;
  std::uint32_t episode_ = 0;
  EpisodeClock clock_;
  BagRecorder bag_;
  TfPublisher tf_;
  MarkerPublisher markers_;
  ContactPublisher contacts_;
  ros::Publisher clock_pub_, state_pub_;
  ros::ServiceServer srv_restart_, srv_pause_, srv_resume_, srv_step_, srv_push_, srv_record_;
  ros::WallTimer timer_;
  boost::recursive_mutex dr_mutex_;
  std::unique_ptr<dynamic_reconfigure::Server<WaveConfig>> dr_;
  bool dr_initialized_ = false;
  diagnostic_updater::Updater diag_;

  bool paused_ = false;
  bool pushed_ = false;
  bool finished_ = false;
  double still_since_ = -1.0;  ///< sim time since which nothing moves (sleep off)
  bool error_logged_ = false;
  ros::WallTime wall_anchor_;
  double sim_anchor_ = 0.0;
  double next_tf_ = 0.0, next_state_ = 0.0, next_refresh_ = 0.0;
  ros::WallTime next_refresh_wall_;
  ros::WallTime rtf_wall_;
  double rtf_sim_ = 0.0;
  double achieved_rtf_ = 0.0;
  bool behind_ = false;
  std::uint64_t behind_ticks_ = 0;
};

}  // namespace ros_bridge
}  // namespace domino_sim
